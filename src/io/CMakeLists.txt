pdamp_add_module(io
    SOURCES vtu_writer.cpp modes_output.cpp
    PUBLIC_DEPS pdamp::modal nlohmann_json::nlohmann_json
    PRIVATE_DEPS tomlplusplus::tomlplusplus)
