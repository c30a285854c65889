bimanip_add_test(test_control
  SOURCES test_trajectories.cpp test_joint_path_trajectory.cpp test_force_control.cpp
    test_pose_servo.cpp
  LIBS bimanip::control)
