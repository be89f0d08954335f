# bench_modal_plate: the modal plate's cost a coupled step; bench_full_plate: the full plate's
# set-up and Newmark step.
add_executable(bench_modal_plate bench_modal_plate.cpp)
target_link_libraries(bench_modal_plate PRIVATE pdamp::plate benchmark::benchmark)
pdamp_target_options(bench_modal_plate)

add_executable(bench_full_plate bench_full_plate.cpp)
target_link_libraries(bench_full_plate PRIVATE pdamp::plate pdamp::config benchmark::benchmark)
target_compile_definitions(bench_full_plate PRIVATE PDAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pdamp_target_options(bench_full_plate)
