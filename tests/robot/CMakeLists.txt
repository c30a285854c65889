bimanip_add_test(test_robot
  SOURCES
    test_cell_loader.cpp
    test_arm_kinematics.cpp
  LIBS bimanip::robot yaml-cpp)
