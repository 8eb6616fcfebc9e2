find_package(benchmark REQUIRED)
add_executable(bench_io bench_io.cpp)
target_link_libraries(bench_io PRIVATE tofmpi_core benchmark::benchmark)
