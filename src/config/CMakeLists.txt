pdamp_add_module(config
    SOURCES load.cpp materials.cpp table_reader.cpp toml_writer.cpp
    PUBLIC_DEPS pdamp::core
    PRIVATE_DEPS tomlplusplus::tomlplusplus)
