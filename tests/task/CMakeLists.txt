bimanip_add_test(test_task
  SOURCES
    test_manipulation_planner.cpp
    test_real_cell.cpp
    test_via_points.cpp
    test_pick_up.cpp
    test_execution_time.cpp
  LIBS bimanip::task)

bimanip_add_test(test_plan_cli SOURCES test_plan_cli.cpp LIBS bimanip::task LABELS cli RUNS_CLI)
bimanip_add_test(test_task_two_sites SOURCES test_manipulation_planner_two_sites.cpp
  LIBS bimanip::task LABELS heavy)
