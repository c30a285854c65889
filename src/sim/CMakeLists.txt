find_package(mujoco REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
bimanip_layer(sim
  SOURCES
    cube_mechanism.cpp
    fault_draw.cpp
    mjcf_compile.cpp
    mjcf_generator.cpp
    mujoco_errors.cpp
    planning_scene.cpp
    renderer.cpp
    sensors.cpp
    sim_cell.cpp
    sim_bench.cpp
    sim_config.cpp
    sticker_cube.cpp
    table_pose.cpp
    two_hand_turn.cpp
  PUBLIC_DEPS bimanip::effector bimanip::cube bimanip::robot Eigen3::Eigen
  PRIVATE_DEPS bimanip::common mujoco::mujoco OpenGL::EGL yaml-cpp spdlog::spdlog nlohmann_json::nlohmann_json fmt::fmt
)
