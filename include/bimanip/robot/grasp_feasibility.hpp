#pragma once
// Grasp feasibility for both arms at once (eq. 3-4 of the paper): each gripper's pose reachable
// within the joint limits (closed-form IK, every branch), the jaws wide enough, and no collision
// between the arms (capsule model: links, gripper bodies, jaws). For a face turn, also joint 6's
// range through the turn and the clearance half-way and at the end. Fast enough for the planner
// to call thousands of times per plan (a few microseconds per check; see bench kinematics).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "bimanip/robot/cell_kinematics.hpp"
#include "bimanip/robot/grasp.hpp"

namespace bimanip::robot {

struct GraspCheck {
  enum class Reason {
    Feasible,
    JawWidth,
    OutOfReach,
    JointLimit,
    Collision,
    TurnLimit
  } reason = Reason::Feasible;
  std::string message;             // which arm, which grasp, which joint or capsule pair
  std::array<JointVector, 2> q{};  // both arms' joints when feasible
  double clearance_m = 0.0;        // smallest gap between the arms when feasible

  [[nodiscard]] bool feasible() const { return reason == Reason::Feasible; }
};
[[nodiscard]] const char* to_string(GraspCheck::Reason reason);

// A face turn: one arm holds the other two slices (f2, from the opposite face), the other
// turns the face's slice (f1, from that face).
struct TurnGraspPair {
  int holder_arm = 0;  // 0 or 1; the turner is the other arm
  Grasp holder;        // f2 from opposite(face)
  Grasp turner;        // f1 from face
};
// All 2 arms x 4 x 4 = 32 pairs for turning `face`.
[[nodiscard]] std::vector<TurnGraspPair> turn_grasp_pairs(Face face, const GraspGeometry& geometry);

class GraspFeasibility {
 public:
  struct Options {
    double min_clearance_m = 0.005;  // capsules closer than this count as colliding
  };

  explicit GraspFeasibility(const CellKinematics& cell);  // keeps a reference
  GraspFeasibility(const CellKinematics& cell, Options options);

  // Arm i holds grasps[i] of the cube at T_world_cube (eq. 3 or 4 by which arm has which).
  // With `prefer`, the solutions nearest to those joint vectors are tried first.
  [[nodiscard]] GraspCheck check(const Eigen::Isometry3d& T_world_cube,
                                 const std::array<const Grasp*, 2>& grasps,
                                 const std::array<JointVector, 2>* prefer = nullptr) const;

  // The pair holds the cube and the turner turns its face by `quarter_turns` clockwise quarter
  // turns (1, 2, 3 or -1) with joint 6 alone; a half turn may go either way.
  [[nodiscard]] GraspCheck check_turn(const Eigen::Isometry3d& T_world_cube,
                                      const TurnGraspPair& pair, int quarter_turns,
                                      const std::array<JointVector, 2>* prefer = nullptr) const;

 private:
  // Smallest clearance between the two arms and the capsule pair where it is.
  struct Gap {
    double clearance_m;
    int a, b;
  };
  [[nodiscard]] Gap gap(const ArmCapsules& x, const ArmCapsules& y) const;
  GraspCheck solve(const Eigen::Isometry3d& T_world_cube, const std::array<const Grasp*, 2>& grasps,
                   const std::array<JointVector, 2>* prefer, int turner, int quarter_turns) const;

  const CellKinematics& cell_;
  Options options_;
};

// Which pairs can turn each face of the cube at one pose: what `bimanip cell` prints and what a
// planner needs to choose a turn or a re-grasp.
struct FeasibleTurnPair {
  TurnGraspPair pair;
  std::vector<int> quarter_turns;  // of 1, 2, 3: the turns this pair can make
  std::array<JointVector, 2> q{};  // both arms' joints at the grasp (for the first turn listed)
  double clearance_m = 0.0;
};
struct FaceTurnFeasibility {
  Face face = Face::U;
  std::vector<FeasibleTurnPair> feasible;
  int pairs_checked = 0;
  std::array<int, 6> failures_by_reason{};  // indexed by GraspCheck::Reason
  std::string example_failure;              // the message of the furthest-reaching failure
};
[[nodiscard]] std::array<FaceTurnFeasibility, 6> face_turn_feasibility(
    const GraspFeasibility& feasibility, const GraspGeometry& geometry,
    const Eigen::Isometry3d& T_world_cube);

// Eq. (5), the closed-chain constraint: the cube pose reached through arm 0 minus the one reached
// through arm 1, [position (m); rotation vector (rad)] in the world frame, for grasp features
// T_cube_feature[i] (the turner's after the turn: turned_feature()). Zero when the chain closes.
[[nodiscard]] Eigen::Matrix<double, 6, 1> loop_closure_residual(
    const CellKinematics& cell, const std::array<JointVector, 2>& q,
    const std::array<Eigen::Isometry3d, 2>& T_cube_feature);

}  // namespace bimanip::robot
