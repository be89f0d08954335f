# Fuzz targets of the readers of user files: the case and sweep parsers, the Gmsh reader, the
# basis-file reader and the timeseries reader (fuzz_entry.hpp). With PDAMP_FUZZ (the `fuzz`
# preset: clang, libFuzzer, ASan and UBSan) each is a libFuzzer program, and its test runs it for
# PDAMP_FUZZ_SECONDS from its seeds; otherwise each is replayed over its seeds and its
# regressions/ (every input that ever crashed a reader goes there), a fast test of every build.

set(seeds_case ${PROJECT_SOURCE_DIR}/configs ${PROJECT_SOURCE_DIR}/tests/data)
set(seeds_sweep ${PROJECT_SOURCE_DIR}/configs/sweeps)
set(seeds_gmsh ${CMAKE_CURRENT_SOURCE_DIR}/seeds/gmsh)
set(seeds_basis ${CMAKE_CURRENT_SOURCE_DIR}/seeds/basis)
set(seeds_timeseries ${CMAKE_CURRENT_SOURCE_DIR}/seeds/timeseries)

set(deps_case pdamp::config)
set(deps_sweep pdamp::study)
set(deps_gmsh pdamp::mesh)
set(deps_basis pdamp::modal)
set(deps_timeseries pdamp::io)

foreach(reader IN ITEMS case sweep gmsh basis timeseries)
    set(target fuzz_${reader})
    set(regressions "")
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${reader})
        set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${reader})
    endif()
    if(PDAMP_FUZZ)
        add_executable(${target} ${target}.cpp)
        target_link_options(${target} PRIVATE -fsanitize=fuzzer)
        # A corpus of its own in the build tree: libFuzzer adds what it finds to the first folder.
        set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus_${reader})
        file(MAKE_DIRECTORY ${corpus})
        add_test(NAME ${target}
                 COMMAND ${target} -max_total_time=${PDAMP_FUZZ_SECONDS} -timeout=10
                         -rss_limit_mb=2048 -print_final_stats=1
                         -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash_${reader}-
                         ${corpus} ${seeds_${reader}} ${regressions})
        set_tests_properties(${target} PROPERTIES LABELS fuzz)
    else()
        add_executable(${target} ${target}.cpp replay_main.cpp)
        add_test(NAME ${target}_replay COMMAND ${target} ${seeds_${reader}} ${regressions})
        set_tests_properties(${target}_replay PROPERTIES LABELS fast)
    endif()
    target_link_libraries(${target} PRIVATE ${deps_${reader}})
    target_compile_definitions(${target} PRIVATE PDAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    pdamp_target_options(${target})
endforeach()
