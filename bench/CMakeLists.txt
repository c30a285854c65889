find_package(benchmark REQUIRED)
# Benchmarks print figures; they never assert on time. Run them by hand or via `bimanip bench`.
add_executable(bench_skill_engine bench_skill_engine.cpp)
target_link_libraries(bench_skill_engine PRIVATE bimanip::skill_library bimanip::plant benchmark::benchmark)
bimanip_warnings(bench_skill_engine)
