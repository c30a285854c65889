bimanip_add_test(test_agents
  SOURCES test_lock_step.cpp
  LIBS bimanip::agents bimanip::plant nlohmann_json::nlohmann_json)
bimanip_add_test(test_agents_sim
  SOURCES test_plan_execution.cpp
  LIBS bimanip::agents bimanip::sim)
bimanip_add_test(test_run_cli
  SOURCES test_run_cli.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS cli)
target_include_directories(test_run_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(test_run_cli bimanip_cli)
bimanip_add_test(test_run_slow
  SOURCES test_run_slow.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS slow)
target_include_directories(test_run_slow PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(test_run_slow bimanip_cli)
