bimanip_add_test(test_task
  SOURCES
    test_manipulation_planner.cpp
  LIBS bimanip::task)
