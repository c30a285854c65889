find_package(benchmark REQUIRED)
# Benchmarks print figures; they never assert on time. Run them by hand or via `bimanip bench`.
add_executable(bench_plan bench_plan.cpp)
target_link_libraries(bench_plan PRIVATE bimanip::task)
bimanip_warnings(bench_plan)
