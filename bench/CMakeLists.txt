find_package(benchmark REQUIRED)
add_executable(bench_fast bench_fast.cpp)  # fast engine vs reference (issue 5)
target_link_libraries(bench_fast PRIVATE rheo rheo_options benchmark::benchmark)
