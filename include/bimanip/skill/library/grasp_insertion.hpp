#pragma once
// How deep a grasp's jaws go into the cube before closing: f1 immobilises the one layer under
// the approached face, f2 the two layers next to it (robot::GraspType).

#include "bimanip/robot/arm_model.hpp"
#include "bimanip/robot/grasp.hpp"

namespace bimanip::skill::library {

// How far the jaw tips go past the approached face: the type's layers less a clearance to the
// next layer, at most the jaws' depth (as robot::make_grasp places the grasp frames).
double grasp_insertion_m(robot::GraspType type, double cube_size_m,
                         const robot::GripperModel& gripper,
                         double clearance_m = robot::kLayerClearanceM);

}  // namespace bimanip::skill::library
