bimanip_add_test(test_agents
  SOURCES test_lock_step.cpp
  LIBS bimanip::agents bimanip::plant nlohmann_json::nlohmann_json)
bimanip_add_test(test_agents_sim
  SOURCES test_plan_execution.cpp
  LIBS bimanip::agents bimanip::sim)
