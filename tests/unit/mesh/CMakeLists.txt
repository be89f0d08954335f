pdamp_add_test(test_mesh
    SOURCES test_structured_plate.cpp test_gmsh_reader.cpp test_node_selection.cpp
    DEPS pdamp::mesh)
