add_executable(bench_plate bench_modal_plate.cpp)
target_link_libraries(bench_plate PRIVATE pdamp::plate benchmark::benchmark)
pdamp_target_options(bench_plate)
