pdamp_add_test(test_io
    SOURCES test_vtu_writer.cpp test_modes_output.cpp test_run_vtk.cpp
    DEPS pdamp::io pdamp::config)
