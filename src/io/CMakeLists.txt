pdamp_add_module(io
    SOURCES vtu_writer.cpp modes_output.cpp run_vtk.cpp timeseries_csv.cpp
    PUBLIC_DEPS pdamp::modal pdamp::sim nlohmann_json::nlohmann_json
    PRIVATE_DEPS tomlplusplus::tomlplusplus fmt::fmt)
