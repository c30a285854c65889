find_package(benchmark REQUIRED)
# Benchmarks print figures; they never assert on time. Run them by hand or via `bimanip bench`.

add_executable(bench_cube bench_cube.cpp)
target_link_libraries(bench_cube PRIVATE bimanip::cube benchmark::benchmark)
bimanip_warnings(bench_cube)

add_executable(bench_vision bench_vision.cpp)
target_link_libraries(bench_vision PRIVATE bimanip::vision benchmark::benchmark)
# The seeded scene generator is shared with the vision tests.
target_include_directories(bench_vision PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(bench_vision PRIVATE BIMANIP_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
bimanip_warnings(bench_vision)
