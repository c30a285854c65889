#pragma once
// The paper's two grasp types: f1 immobilises the one layer under the approached face, f2 the
// two layers next to it. The type decides how deep the jaws go into the cube before closing.

#include <string>
#include <string_view>

#include "bimanip/robot/arm_model.hpp"
#include "bimanip/robot/grasp.hpp"

namespace bimanip::skills {

using robot::GraspType;

std::string_view to_string(GraspType type);  // "f1", "f2"
// Throws std::invalid_argument naming the text if it is neither "f1" nor "f2".
GraspType parse_grasp_type(std::string_view text);

// How far the jaw tips go past the approached face: the type's layers less a clearance to the
// next layer, at most the jaws' depth (as robot::make_grasp places the grasp frames).
double grasp_insertion_m(GraspType type, double cube_size_m, const robot::GripperModel& gripper,
                         double clearance_m = 0.002);

}  // namespace bimanip::skills
