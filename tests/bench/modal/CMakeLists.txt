add_executable(bench_modal bench_offline.cpp)
target_link_libraries(bench_modal PRIVATE pdamp::io pdamp::config benchmark::benchmark)
target_compile_definitions(bench_modal PRIVATE PDAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pdamp_target_options(bench_modal)
