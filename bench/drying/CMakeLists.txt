# Drying-core benchmarks (print figures; never run as tests).
add_executable(bench_drying_throughput drying_throughput.cpp)
target_link_libraries(bench_drying_throughput PRIVATE kiln::particles kiln_warnings)
