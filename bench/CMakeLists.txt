find_package(benchmark REQUIRED)
# Benchmarks print figures; they never assert on time. Run them by hand or via `bimanip bench`.

add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE bimanip::sim bimanip::robot)
bimanip_warnings(bench_sim)
