bimanip_add_test(test_cli SOURCES test_cli.cpp test_cube_cli.cpp test_solve_cli.cpp test_robot_cli.cpp LIBS bimanip::cube nlohmann_json::nlohmann_json yaml-cpp LABELS cli RUNS_CLI)
bimanip_add_test(test_campaign SOURCES test_campaign.cpp test_run_bench.cpp LIBS bimanip_campaign)
bimanip_add_test(test_campaign_cli SOURCES test_campaign_cli.cpp
  LIBS nlohmann_json::nlohmann_json LABELS cli RUNS_CLI)
bimanip_add_test(test_cube_view_reader SOURCES test_cube_view_reader.cpp
  LIBS bimanip_cube_view_reader bimanip::sim bimanip::cube LABELS heavy)
