#include "bimanip/robot/grasp_type.hpp"

#include <stdexcept>
#include <string>

namespace bimanip::robot {

std::string_view to_string(GraspType type) { return type == GraspType::F1 ? "f1" : "f2"; }

GraspType parse_grasp_type(std::string_view text) {
  if (text == "f1") return GraspType::F1;
  if (text == "f2") return GraspType::F2;
  throw std::invalid_argument("grasp type '" + std::string(text) + "' is neither f1 nor f2");
}

}  // namespace bimanip::robot
