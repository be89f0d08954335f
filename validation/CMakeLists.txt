# The validation of the reduced plate against the full one (validate.py says what it
# runs and asserts): `cmake --build --preset release --target validate` writes
# validation/report.md and its figures in the build tree, and fails when a threshold does.
set(PDAMP_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python with matplotlib for the validation (Debian's; python3 on PATH may lack it)")
add_custom_target(validate
    COMMAND ${PDAMP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/validate.py --pdamp $<TARGET_FILE:pdamp>
            --configs ${PROJECT_SOURCE_DIR}/configs --out ${CMAKE_CURRENT_BINARY_DIR}
    # The reduced basis against its size, plain and enriched, judged against the full run
    # above; appended to report.md.
    COMMAND ${PDAMP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/basis_study.py --pdamp $<TARGET_FILE:pdamp>
            --case ${PROJECT_SOURCE_DIR}/configs/fig8a_empty.toml
            --out ${CMAKE_CURRENT_BINARY_DIR}/basis_study
            --reference ${CMAKE_CURRENT_BINARY_DIR}/runs/fig8a_empty-full
            --append-to ${CMAKE_CURRENT_BINARY_DIR}/report.md
    DEPENDS pdamp
    USES_TERMINAL
    COMMENT "Full against reduced plate: ${CMAKE_CURRENT_BINARY_DIR}/report.md")

# The study's three findings (Fig. 5 slope, Fig. 4 and Fig. 6 differences), each from
# precision-driven seed ensembles, with 95 % intervals and a verdict (validation/findings.py):
# `cmake --build --preset release --target findings` writes findings/findings.md and its
# figures in the build tree; a second build resumes the sweeps where they stopped.
add_custom_target(findings
    COMMAND ${PDAMP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/findings.py --pdamp $<TARGET_FILE:pdamp>
            --configs ${PROJECT_SOURCE_DIR}/configs --out ${CMAKE_CURRENT_BINARY_DIR}/findings
            --jobs 2
    DEPENDS pdamp
    USES_TERMINAL
    COMMENT "The study's findings with their uncertainty: ${CMAKE_CURRENT_BINARY_DIR}/findings/findings.md")

# The speed figures docs and notes quote, measured now (validation/benchmarks.py): the
# benchmark programs and the default run, into benchmarks.md in the build tree.
if(PDAMP_BUILD_BENCHMARKS)
    add_custom_target(benchmarks
        COMMAND ${PDAMP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks.py --build ${PROJECT_BINARY_DIR}
                --source ${PROJECT_SOURCE_DIR} --out ${PROJECT_BINARY_DIR}/benchmarks
        DEPENDS pdamp bench_dem bench_modal_plate bench_modal bench_surrogate
        USES_TERMINAL
        COMMENT "Speed figures: ${PROJECT_BINARY_DIR}/benchmarks/benchmarks.md")
endif()

# A 24-case sweep on 1, 2 and 3 MPI ranks and an estimate for 64 (validation/mpi_scaling.py):
# mpi_scaling.md and its figure in the build tree (docs/cluster.md, "Speed").
add_custom_target(mpi_scaling
    COMMAND ${PDAMP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_scaling.py --pdamp $<TARGET_FILE:pdamp>
            --configs ${PROJECT_SOURCE_DIR}/configs --out ${CMAKE_CURRENT_BINARY_DIR}/mpi_scaling
    DEPENDS pdamp
    USES_TERMINAL
    COMMENT "Sweep on MPI ranks: ${CMAKE_CURRENT_BINARY_DIR}/mpi_scaling/mpi_scaling.md")

# Its short version in the test suite: coarse mesh, 20 ms, looser thresholds of its own.
if(PDAMP_BUILD_TESTS)
    add_test(NAME validation_short
             COMMAND ${PDAMP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/validate.py --short
                     --pdamp $<TARGET_FILE:pdamp> --configs ${PROJECT_SOURCE_DIR}/configs
                     --out ${CMAKE_CURRENT_BINARY_DIR}/short)
    set_tests_properties(validation_short PROPERTIES LABELS slow TIMEOUT 900)
    # The sensitivity analysis of designs over ranges, on answers of a known law (seconds).
    add_test(NAME sensitivity_analysis
             COMMAND ${PDAMP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_sensitivity.py)
    # The findings' statistics (slope, Birge widening, Welch) on exact answers (seconds).
    add_test(NAME findings_statistics
             COMMAND ${PDAMP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_findings.py)
endif()
