bimanip_add_test(test_cli SOURCES test_cli.cpp test_cube_cli.cpp test_solve_cli.cpp test_robot_cli.cpp LIBS bimanip::cube nlohmann_json::nlohmann_json yaml-cpp LABELS cli RUNS_CLI)
