bimanip_add_test(test_agents
  SOURCES test_lock_step.cpp test_cube_task.cpp
  LIBS bimanip::agents bimanip::plant nlohmann_json::nlohmann_json)
bimanip_add_test(test_agents_sim
  SOURCES test_plan_execution.cpp
  LIBS bimanip::agents bimanip::sim)
bimanip_add_test(test_run_cli
  SOURCES test_run_cli.cpp
  LIBS bimanip::cube nlohmann_json::nlohmann_json
  LABELS cli RUNS_CLI)
bimanip_add_test(test_run_solve
  SOURCES test_run_solve.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS cli heavy RUNS_CLI)
bimanip_add_test(test_run_slow
  SOURCES test_run_slow.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS slow RUNS_CLI)
