find_package(benchmark REQUIRED)
add_executable(vdem_bench_step bench_step.cpp)
target_link_libraries(vdem_bench_step PRIVATE vdem::framework benchmark::benchmark)
target_compile_definitions(vdem_bench_step PRIVATE VDEM_DATA_ROOT="${VDEM_DATA_ROOT}")
