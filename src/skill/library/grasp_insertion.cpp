#include "bimanip/skill/library/grasp_insertion.hpp"

#include <algorithm>

namespace bimanip::skill::library {

double grasp_insertion_m(robot::GraspType type, double cube_size_m,
                         const robot::GripperModel& gripper, double clearance_m) {
  return std::min(gripper.jaw_depth_m, robot::layers_held(type) * cube_size_m / 3 - clearance_m);
}

}  // namespace bimanip::skill::library
