bimanip_add_test(test_agents
  SOURCES test_lock_step.cpp
  LIBS bimanip::agents bimanip::plant nlohmann_json::nlohmann_json)
