# The examples in configs/ are documentation: each must pass `pdamp check`.
file(GLOB example_configs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/*.toml)
list(FILTER example_configs EXCLUDE REGEX "materials\\.toml$")
foreach(config IN LISTS example_configs)
    get_filename_component(stem ${config} NAME_WE)
    add_test(NAME check_${stem} COMMAND pdamp check ${config})
    set_tests_properties(check_${stem} PROPERTIES LABELS fast)
    # ... and must run, coarse (a short impact phase on a coarse mesh).
    add_test(NAME run_coarse_${stem}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_coarse.sh $<TARGET_FILE:pdamp> ${config})
    set_tests_properties(run_coarse_${stem} PROPERTIES LABELS configs)
endforeach()

# So are the sweeps in configs/sweeps/: each must expand to its cases, every one of them checked.
file(GLOB example_sweeps CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/sweeps/*.toml)
foreach(sweep IN LISTS example_sweeps)
    get_filename_component(stem ${sweep} NAME_WE)
    add_test(NAME sweep_list_${stem} COMMAND pdamp sweep ${sweep} --list)
    set_tests_properties(sweep_list_${stem} PROPERTIES LABELS fast)
endforeach()

# Exit codes and messages of the command line (docs/interface.md: 0 success, 2 bad input).
add_test(NAME cli_exit_codes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_exit_codes.sh $<TARGET_FILE:pdamp>
                 ${PROJECT_SOURCE_DIR}/configs)
set_tests_properties(cli_exit_codes PROPERTIES LABELS fast)

# pdamp sweep end to end on a coarse plate: --jobs, --resume, --case, --collect, failures.
add_test(NAME sweep_cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli.sh $<TARGET_FILE:pdamp>
                 ${PROJECT_SOURCE_DIR}/configs)
set_tests_properties(sweep_cli PROPERTIES LABELS fast)

# Processes sharing a cache compute each basis and bed once (core/file_lock.hpp).
add_test(NAME cache_sharing
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cache_sharing.sh $<TARGET_FILE:pdamp>
                 ${PROJECT_SOURCE_DIR}/configs)
set_tests_properties(cache_sharing PROPERTIES LABELS fast)

# pdamp sweep on MPI ranks: the files of --jobs 1, a killed rank, --resume (study/sweep_mpi.hpp).
# Disabled: its rank kills race the cases on an idle machine (they finish first); run it by hand.
if(MPI_CXX_FOUND)
    add_test(NAME mpi_sweep
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_sweep.sh $<TARGET_FILE:pdamp>
                     ${PROJECT_SOURCE_DIR}/configs)
    set_tests_properties(mpi_sweep PROPERTIES LABELS "slow;mpi" SKIP_RETURN_CODE 77
                                              TIMEOUT 1500 RUN_SERIAL TRUE)
endif()

# The SLURM scripts of scripts/slurm/, checked and run without a scheduler.
add_test(NAME slurm_scripts
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_scripts.sh $<TARGET_FILE:pdamp>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_scripts PROPERTIES LABELS fast)

# The code is formatted with the root .clang-format (STYLE: warnings and format in CI).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
    file(GLOB_RECURSE formatted_sources CONFIGURE_DEPENDS
         ${PROJECT_SOURCE_DIR}/include/*.hpp ${PROJECT_SOURCE_DIR}/src/*.cpp
         ${PROJECT_SOURCE_DIR}/src/*.hpp ${PROJECT_SOURCE_DIR}/apps/*.cpp
         ${PROJECT_SOURCE_DIR}/apps/*.hpp ${PROJECT_SOURCE_DIR}/tests/*.cpp
         ${PROJECT_SOURCE_DIR}/tests/*.hpp)
    add_test(NAME clang_format COMMAND ${CLANG_FORMAT} --dry-run -Werror ${formatted_sources})
    set_tests_properties(clang_format PROPERTIES LABELS fast)
endif()

# Bad input of every kind: exit code 2 before any expensive work, naming what is wrong.
add_test(NAME bad_input
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh $<TARGET_FILE:pdamp>
                 ${PROJECT_SOURCE_DIR}/configs)
set_tests_properties(bad_input PROPERTIES LABELS fast)

# Provenance: case.toml reruns the run bit for bit; summary.json and modes.json say how they
# were made; a results folder never mixes two runs.
add_test(NAME provenance
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/provenance.sh $<TARGET_FILE:pdamp>
                 ${PROJECT_SOURCE_DIR}/configs)
set_tests_properties(provenance PROPERTIES LABELS fast)
