bimanip_add_test(test_sim
  SOURCES
    test_cell_yaml.cpp
    test_cube_mechanism.cpp
    test_fault_draw.cpp
    test_planning_scene.cpp
    test_rendering.cpp
    test_sim_cell.cpp
    test_sim_config.cpp
    test_table_pose.cpp
    test_sticker_cube.cpp
    test_two_hand_turn.cpp
  LIBS bimanip::sim bimanip::robot)
bimanip_add_test(test_sim_cli SOURCES test_sim_cli.cpp
  LIBS bimanip::sim nlohmann_json::nlohmann_json LABELS cli RUNS_CLI)
bimanip_add_test(test_closed_chain_bench_cli SOURCES test_closed_chain_bench_cli.cpp
  LIBS nlohmann_json::nlohmann_json LABELS cli bench RUNS_CLI)
bimanip_add_test(test_sim_skills SOURCES test_face_turn_sim.cpp test_cell_io_camera.cpp
  LIBS bimanip::sim bimanip::skill_library)
