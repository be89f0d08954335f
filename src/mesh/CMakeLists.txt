pdamp_add_module(mesh
    SOURCES tet10_mesh.cpp structured_plate.cpp topology.cpp node_selection.cpp gmsh_reader.cpp
    PUBLIC_DEPS pdamp::core)
