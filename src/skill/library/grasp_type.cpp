#include "bimanip/skill/library/grasp_type.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace bimanip::skills {

std::string_view to_string(GraspType type) { return type == GraspType::F1 ? "f1" : "f2"; }

GraspType parse_grasp_type(std::string_view text) {
  if (text == "f1") return GraspType::F1;
  if (text == "f2") return GraspType::F2;
  throw std::invalid_argument("grasp type '" + std::string(text) + "' is neither f1 nor f2");
}

double grasp_insertion_m(GraspType type, double cube_size_m, const robot::GripperModel& gripper,
                         double clearance_m) {
  const int layers = type == GraspType::F1 ? 1 : 2;
  return std::min(gripper.jaw_depth_m, layers * cube_size_m / 3 - clearance_m);
}

}  // namespace bimanip::skills
