add_executable(bench_dem bench_dem.cpp)
target_link_libraries(bench_dem PRIVATE pdamp::dem benchmark::benchmark)
target_compile_definitions(bench_dem PRIVATE PDAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pdamp_target_options(bench_dem)
