add_executable(pdamp
    main.cpp
    check.cpp
    compare.cpp
    contact.cpp
    modes.cpp
    option_checks.cpp
    run.cpp
    shake.cpp
    sweep.cpp)
target_link_libraries(pdamp PRIVATE pdamp::core pdamp::config pdamp::dem pdamp::modal pdamp::sim pdamp::io pdamp::analysis
                                    pdamp::study CLI11::CLI11 fmt::fmt)
set_target_properties(pdamp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
pdamp_target_options(pdamp)
