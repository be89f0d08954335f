add_executable(bench_fem bench_assembly.cpp)
target_link_libraries(bench_fem PRIVATE pdamp::fem benchmark::benchmark)
pdamp_target_options(bench_fem)
