# The kinematics benchmark as a small library: KDL stays here (never in bimanip::robot); the CLI's
# `bench kinematics` and bench/bench_kinematics both link it.
find_package(orocos_kdl REQUIRED)
add_library(bimanip_bench_kinematics STATIC kinematics_benchmark.cpp kdl_chain.cpp)
target_include_directories(bimanip_bench_kinematics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(bimanip_bench_kinematics
  PUBLIC bimanip::robot nlohmann_json::nlohmann_json
  PRIVATE bimanip::common ${orocos_kdl_LIBRARIES})
bimanip_warnings(bimanip_bench_kinematics)
