bimanip_layer(control
  SOURCES
    trapezoidal_profile.cpp
    joint_trajectory.cpp
    joint_path_trajectory.cpp
    cartesian_trajectory.cpp
    pose_servo.cpp
    wrench_compensation.cpp
    position_force_controller.cpp
    gripper_controller.cpp
    arm_controller.cpp
  PUBLIC_DEPS bimanip::effector bimanip::robot Eigen3::Eigen
  PRIVATE_DEPS fmt::fmt
)
