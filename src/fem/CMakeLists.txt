pdamp_add_module(fem
    SOURCES tet_quadrature.cpp tet10_shape.cpp tet10_element.cpp tet10_geometry.cpp dof_map.cpp
            assembly.cpp surface_weights.cpp interface_operators.cpp
            rigid_tie.cpp
    PUBLIC_DEPS pdamp::mesh)
