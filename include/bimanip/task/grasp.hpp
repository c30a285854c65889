#pragma once
// A grasp of the cube by one parallel-jaw gripper, relative to the cube frame F_o (the paper's
// ^o_f T): the gripper approaches the face `side` along its inward normal, closes its jaws across
// one diagonal of that face and immobilises one layer (f1) or two layers (f2). The four rolls
// are the two diagonals times the two jaw sides, 90 degrees apart.

#include <Eigen/Geometry>
#include <string>

#include "bimanip/cube/cubie_cube.hpp"
#include "bimanip/robot/grasp.hpp"

namespace bimanip::task {

struct Grasp {
  cube::Face side = cube::Face::U;
  robot::GraspType type = robot::GraspType::F1;
  int roll = 0;  // 0..3: jaw direction at 45 + 90*roll degrees about the outward normal

  bool operator==(const Grasp&) const = default;
};

inline constexpr int kGrasps = 6 * 2 * 4;
int grasp_index(const Grasp& g);
Grasp grasp_from_index(int index);
std::string grasp_name(const Grasp& g);  // e.g. "f1@R/r2"

// Tool frame F_e relative to F_o when holding `g`: robot/'s grasp feature frame (eq. 2, z along
// the approach into the cube, y along the jaw-closing direction), whose diagonal and jaw side
// are the ones at this grasp's roll.
Eigen::Isometry3d T_cube_tool(const Grasp& g, const robot::GraspGeometry& geometry);
// robot/'s description of the same grasp.
robot::Grasp robot_grasp(const Grasp& g, const robot::GraspGeometry& geometry);

// The grasp's roll after the layer it holds turned by `quarter_turns` clockwise (seen from
// outside `side`) relative to the cube frame.
Grasp turned(const Grasp& g, int quarter_turns);

// True when the two grippers would touch the same cubie or overlap layers, so they cannot hold
// the cube together (same side, two f2 grasps from opposite sides, a shared corner).
bool jaws_conflict(const Grasp& a, const Grasp& b);

}  // namespace bimanip::task
