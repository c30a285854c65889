bimanip_add_test(test_robot
  SOURCES
    test_arm_kinematics.cpp
    test_camera_view.cpp
    test_capsule.cpp
    test_cell_loader.cpp
    test_cube_frames.cpp
    test_grasp_feasibility.cpp
    test_grasp_id.cpp
    test_straight_line_ik.cpp
    test_urdf_chain.cpp
  LIBS bimanip::robot yaml-cpp)
