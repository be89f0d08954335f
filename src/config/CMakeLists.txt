pdamp_add_module(config
    SOURCES case_hash.cpp load.cpp materials.cpp standalone_case.cpp table_reader.cpp
            toml_value.cpp toml_writer.cpp
    PUBLIC_DEPS pdamp::core tomlplusplus::tomlplusplus)
