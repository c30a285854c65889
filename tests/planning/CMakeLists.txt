bimanip_add_test(test_planning SOURCES test_joint_path_planner.cpp LIBS bimanip::planning bimanip::robot)
bimanip_add_test(test_bench_reach_cli SOURCES test_bench_reach_cli.cpp
  LIBS nlohmann_json::nlohmann_json LABELS cli RUNS_CLI)
