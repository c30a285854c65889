find_package(benchmark REQUIRED)
# Benchmarks print figures; they never assert on time. Run them by hand or via `bimanip bench`.
