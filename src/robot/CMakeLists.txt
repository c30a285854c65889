bimanip_layer(robot
  SOURCES
    arm_kinematics.cpp
    cell_loader.cpp
    closed_form_ik.cpp
  PUBLIC_DEPS
    Eigen3::Eigen
  PRIVATE_DEPS
    yaml-cpp
)
target_compile_definitions(bimanip_robot PRIVATE BIMANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
