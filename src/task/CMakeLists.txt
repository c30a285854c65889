bimanip_layer(task
  SOURCES
    cube_orientation.cpp
    grasp.cpp
    motion_time_model.cpp
    planning_cell.cpp
    turn_option.cpp
    transition.cpp
    manipulation_plan.cpp
    manipulation_planner.cpp
    fixed_rule_planner.cpp
    co_optimizer.cpp
    skill_plan.cpp
    plan_verifier.cpp
    plan_output.cpp
  PUBLIC_DEPS bimanip::cube Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt
)
