find_package(benchmark REQUIRED)
# Benchmarks print figures; they never assert on time. Run them by hand or via `bimanip bench`.

add_executable(bench_cube bench_cube.cpp)
target_link_libraries(bench_cube PRIVATE bimanip::cube benchmark::benchmark)
bimanip_warnings(bench_cube)

add_executable(bench_solver bench_solver.cpp)
target_link_libraries(bench_solver PRIVATE bimanip::cube)
bimanip_warnings(bench_solver)

add_executable(bench_skill_engine bench_skill_engine.cpp)
target_link_libraries(bench_skill_engine PRIVATE bimanip::skill_library bimanip::plant benchmark::benchmark)
bimanip_warnings(bench_skill_engine)

add_executable(bench_kinematics bench_kinematics.cpp)
target_link_libraries(bench_kinematics PRIVATE bimanip_bench_kinematics)
bimanip_warnings(bench_kinematics)

add_executable(bench_plan bench_plan.cpp)
target_link_libraries(bench_plan PRIVATE bimanip::task)
bimanip_warnings(bench_plan)

add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE bimanip::sim bimanip::robot)
bimanip_warnings(bench_sim)

add_executable(bench_vision bench_vision.cpp)
target_link_libraries(bench_vision PRIVATE bimanip::vision bimanip::sim benchmark::benchmark)
# The seeded scene generator is shared with the vision tests.
target_include_directories(bench_vision PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(bench_vision PRIVATE BIMANIP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
bimanip_warnings(bench_vision)
