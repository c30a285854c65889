#pragma once
// A manipulation plan as the skill layer consumes it: a flat list of parameterised skills
// (Reach, Grasp, Turn, Release, Transfer), each for one arm, with its joint goal and the poses
// that define it. Plain data: nothing here runs anything.

#include <Eigen/Geometry>
#include <string>
#include <string_view>
#include <vector>

#include "bimanip/robot/grasp_id.hpp"
#include "bimanip/task/manipulation_plan.hpp"

namespace bimanip::task {

enum class SkillKind { Reach, Grasp, Turn, Release, Transfer };
std::string_view skill_name(SkillKind kind);

// The part of the plan a step belongs to (the executor treats a slide's steps differently).
enum class StepPurpose {
  FirstGrasp,
  FirstGraspDuringCarry,  // the free arm reaches while the holder carries the cube
  Slide,
  FullRegrasp,
  Transfer,
  TransferDuringCarry,  // the other arm reaches while the holder carries the cube
  Turn,
  Release,
};
// "first grasp", "first grasp (during the carry)", "slide", "full re-grasp", ...
std::string_view purpose_name(StepPurpose purpose);

struct SkillStep {
  SkillKind skill = SkillKind::Reach;
  Arm arm = Arm::A1;
  double duration_s = 0.0;  // estimated by the motion-time model
  // When the step may start in the two-arm schedule (from the first step): steps of the two arms
  // overlap where they can (both arms reach at the start, the free arm moves while the other
  // carries, a split turn's two wrists, both release at the end). The list order is a valid
  // order too; the plan's estimated_time_s is the latest start_s + duration_s.
  double start_s = 0.0;
  StepPurpose purpose = StepPurpose::FirstGrasp;
  JointVector q_target = JointVector::Zero();  // joint goal (Release: where it opens)
  Eigen::Isometry3d T_world_tool = Eigen::Isometry3d::Identity();  // tool pose at q_target
  // Grasp: what is held and from where.
  robot::GraspId grasp;  // its face is the one the gripper approaches (cube frame)
  Eigen::Vector3d approach_world = Eigen::Vector3d::Zero();  // unit, towards the cube
  // Turn: the face turned, about which world axis (the turner's tool z) and by how much.
  cube::FaceTurn move;
  Eigen::Vector3d axis_world = Eigen::Vector3d::Zero();
  double angle_rad = 0.0;
  // The second wrist of a split turn: this arm turns at the same time as the previous Turn step
  // (the other arm, same start_s), the face turning by the sum; made after it instead, the
  // result is the same.
  bool with_previous = false;
  // The cube rests on a support (the post at home, CubeSite::supported) at the step's end: a
  // Turn's meanwhile, a Transfer's where it puts the cube down (it lifts off one where the
  // holder's step before left it on one).
  bool supported = false;
  // Where the cube is planned to be at the step's end (Transfer: where the holder puts it; Reach:
  // where its goal expects the cube; Turn: where it is turned).
  Eigen::Isometry3d T_world_cube = Eigen::Isometry3d::Identity();
  // Joint via-points of the step's motion (via_points.hpp; empty until add_via_points).
  std::vector<JointVector> via;
};

std::vector<SkillStep> to_skills(const PlanningCell& cell, const ManipulationPlan& plan);

// A Turn on a support about an axis within 60 degrees of horizontal: the turned end layer's edges
// would sweep the support, so the cube is lifted off it for the turn and set down after
// (agents::PlanExecutionOptions::post_lift_m).
bool lifts_off_support(const SkillStep& step);

}  // namespace bimanip::task
