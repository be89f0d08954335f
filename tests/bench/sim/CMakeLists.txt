# bench_surrogate: a whole surrogate case once its basis and table are cached.
add_executable(bench_surrogate bench_surrogate.cpp)
target_link_libraries(bench_surrogate PRIVATE pdamp::sim pdamp::config benchmark::benchmark)
target_compile_definitions(bench_surrogate PRIVATE PDAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pdamp_target_options(bench_surrogate)
