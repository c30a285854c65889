find_package(tinyxml2 REQUIRED)
bimanip_layer(robot
  SOURCES
    arm_kinematics.cpp
    camera_view.cpp
    capsule.cpp
    cell_kinematics.cpp
    cell_loader.cpp
    closed_form_ik.cpp
    cube_frames.cpp
    grasp.cpp
    grasp_id.cpp
    grasp_type.cpp
    grasp_feasibility.cpp
    pose.cpp
    urdf_chain.cpp
  PUBLIC_DEPS
    bimanip::cube
    Eigen3::Eigen
  PRIVATE_DEPS
    tinyxml2::tinyxml2
    yaml-cpp
)
target_compile_definitions(bimanip_robot PRIVATE BIMANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
