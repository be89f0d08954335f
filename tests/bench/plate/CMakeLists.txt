# bench_modal_plate: the modal plate's cost a coupled step.
add_executable(bench_modal_plate bench_modal_plate.cpp)
target_link_libraries(bench_modal_plate PRIVATE pdamp::plate benchmark::benchmark)
pdamp_target_options(bench_modal_plate)
