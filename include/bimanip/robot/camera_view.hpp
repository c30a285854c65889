#pragma once
// Where an arm's eye-in-hand camera looks from: the joints that put the camera `distance_m`
// from a target point along one of a few candidate directions, optical axis on the target.
// Used to take a close view of the cube (the global camera sees it too small to localize).

#include <Eigen/Geometry>
#include <optional>
#include <span>

#include "bimanip/effector/cell_hardware.hpp"
#include "bimanip/robot/arm_kinematics.hpp"

namespace bimanip::robot {

// The camera pose at `distance_m` from `target` along `direction` (from the target towards the
// camera), optical axis (z) on the target, image x horizontal.
Eigen::Isometry3d camera_looking_at(const Eigen::Vector3d& target, const Eigen::Vector3d& direction,
                                    double distance_m);

// The shift, in the tool frame and across the approach axis, that puts the eye camera's centre on
// the line the jaw centre approaches along: where a hand looks at what it is about to grasp from.
Eigen::Vector3d eye_on_approach_axis(const ArmModel& arm);

// The first direction whose camera pose the arm reaches, as joints, with image x horizontal or,
// where the wrist cannot, the camera turned about its axis by a quarter or half turn; nullopt if
// none.
std::optional<JointVector> camera_view_joints(const CellModel& cell, effector::Arm arm,
                                              const Eigen::Vector3d& target, double distance_m,
                                              std::span<const Eigen::Vector3d> directions);

// An arm's view of the handling pose that the run uses: 0.3 m up and to the side of the arm,
// three faces; arm1's and arm2's views show the five faces above the post.
std::optional<JointVector> default_cube_view_joints(const CellModel& cell,
                                                    effector::Arm arm = effector::Arm::A1);

// An arm's view of the handling pose from below, 0.25 m away: the face on the post at a slant
// beside the post, and the arm's side face.
std::optional<JointVector> low_cube_view_joints(const CellModel& cell, effector::Arm arm);

}  // namespace bimanip::robot
