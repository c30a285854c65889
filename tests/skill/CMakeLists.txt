bimanip_add_test(test_skill_engine
  SOURCES test_classic_automata.cpp test_engine.cpp test_compose.cpp test_parameters.cpp
  LIBS bimanip::skill)
bimanip_add_test(test_skill_library
  SOURCES library/test_skills.cpp library/skill_scenarios.cpp library/test_signal_names.cpp
  LIBS bimanip::skill_library bimanip::plant fmt::fmt)
bimanip_add_test(test_skill_commands SOURCES test_skill_commands.cpp LIBS nlohmann_json::nlohmann_json LABELS cli RUNS_CLI)
