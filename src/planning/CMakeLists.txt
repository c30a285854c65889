# Collision-free motion planning: OMPL's planners in the cell's planning scene (sim/).
include(BimanipOmpl)
bimanip_layer(planning
  SOURCES
    joint_path_planner.cpp
    reach_benchmark.cpp
  PUBLIC_DEPS bimanip::sim bimanip::effector bimanip::robot
  PRIVATE_DEPS bimanip_ompl fmt::fmt
)
