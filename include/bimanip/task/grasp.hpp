#pragma once
// What the planner needs of a grasp (robot::GraspId, robot/grasp_id.hpp) beyond its identity:
// where the tool is when holding it, how its roll changes when the held layer turns, and which
// pairs of grasps the two grippers cannot hold at once.

#include <Eigen/Geometry>

#include "bimanip/robot/grasp.hpp"
#include "bimanip/robot/grasp_id.hpp"

namespace bimanip::task {

using robot::grasp_from_index;
using robot::grasp_index;
using robot::grasp_name;
using robot::GraspId;
using robot::kGrasps;

// Tool frame F_e relative to F_o when holding `g`: robot/'s grasp feature frame (eq. 2, z along
// the approach into the cube, y along the jaw-closing direction).
Eigen::Isometry3d T_cube_tool(const GraspId& g, const robot::GraspGeometry& geometry);

// The grasp's roll after the layer it holds turned by `quarter_turns` clockwise (seen from
// outside its face) relative to the cube frame.
GraspId turned(const GraspId& g, int quarter_turns);

// True when the two grippers would touch the same cubie or overlap layers, so they cannot hold
// the cube together (same face, two f2 grasps from opposite faces, a shared corner).
bool jaws_conflict(const GraspId& a, const GraspId& b);

}  // namespace bimanip::task
