bimanip_layer(task
  SOURCES
    cube_orientation.cpp
    grasp.cpp
    pick_up.cpp
    motion_time_model.cpp
    planning_cell.cpp
    turn_option.cpp
    turn_graph.cpp
    transition.cpp
    manipulation_plan.cpp
    manipulation_planner.cpp
    fixed_rule_planner.cpp
    co_optimizer.cpp
    skill_plan.cpp
    plan_verifier.cpp
    plan_output.cpp
    cell_grasp_oracle.cpp
    planner_setup.cpp
    plan_request.cpp
    plan_benchmark.cpp
    time_split.cpp
    via_points.cpp
    execution_time.cpp
  PUBLIC_DEPS bimanip::cube bimanip::robot bimanip::control Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt bimanip::common
)
