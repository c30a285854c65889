#pragma once
// One face turn of the cube by two hands, as a task of library skills: the holder grasps the
// cube (unless it holds it already), the turner reaches and grasps the face's layer, the Turn
// skill rotates it about the turner's approach axis (position-force control by default:
// compliant in Fx, Fy, Fz, torque set-point about z, as MRROC++ did), then the turner and, if
// asked, the holder release. Works on any CellHardware through CellIo (the MuJoCo cell, the
// test plant); grasps come as world tool poses, e.g. from task::SkillStep::T_world_tool.
// The MuJoCo cell's jaws are 90-degree V-grooves (config/cell.yaml gripper.groove_face) that take
// the two cube edges robot/'s face-diagonal grasps close on (diagonal_grasp), as the paper's
// V-shaped jaws do. flat_grasp (jaws on two opposite faces) is for flat jaws: the closed-chain
// bench's cell, with groove_face 0. A Turn success is the turner's roll, not proof that the layer
// turned.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "bimanip/robot/grasp_id.hpp"
#include "bimanip/skill/library/cell_io.hpp"
#include "bimanip/skill/library/grasp_insertion.hpp"
#include "bimanip/skill/parameters.hpp"

namespace bimanip::skill::library {

// A hand's grasp of the cube as the skills take it: where its tool frame is in the world when it
// holds (z: approach into the cube, y: jaw closing), and how many layers it immobilises. Not a
// grasp identity (robot::GraspId): flat_grasp poses are none of the 48.
struct HandGrasp {
  Eigen::Isometry3d T_world_tool = Eigen::Isometry3d::Identity();
  robot::GraspType type = robot::GraspType::F1;
};

// A grasp with the jaws closing on two opposite faces of the cube (not along a diagonal):
// approaching along approach_cube (unit, into the cube, cube frame), closing along closing_cube,
// the jaw centre at the depth robot::make_grasp uses for the type.
HandGrasp flat_grasp(const robot::CellModel& cell, const Eigen::Isometry3d& T_world_cube,
                     robot::GraspType type, const Eigen::Vector3d& approach_cube,
                     const Eigen::Vector3d& closing_cube);

// robot/'s grasp `id` (jaws across a face diagonal, the grooves on two edges) on the cube there.
HandGrasp diagonal_grasp(const robot::CellModel& cell, const Eigen::Isometry3d& T_world_cube,
                         const robot::GraspId& id);

// PositionForce: the turner compliant in Fx, Fy, Fz with a torque set-point about z (MRROC++).
// Position: the rigid baseline; after the same compliant grasp the turner tracks the planned turn
// (from its planned grasp pose) with every axis position-controlled.
enum class TurnControl { PositionForce, Position };

struct FaceTurnRequest {
  Arm turner = Arm::A2;  // the other arm holds the cube
  HandGrasp holder{Eigen::Isometry3d::Identity(), robot::GraspType::F2};
  HandGrasp turner_grasp;
  // The turn: right-handed by angle_rad about axis_world (the plan's axis). The axis must lie
  // along the turner's approach (either sense); the angle a non-zero multiple of pi/2.
  Eigen::Vector3d axis_world = Eigen::Vector3d::UnitX();
  double angle_rad = 1.5707963267948966;
  bool holder_is_holding = false;  // the holder grips the cube already: skip its reach and grasp
  bool release_holder = true;      // the holder lets go at the end too (the cube must rest)
  bool release_on_failure = true;  // after a failure both hands open and retreat
  TurnControl control = TurnControl::PositionForce;
  double approach_distance_m = 0.06;  // Reach's pre-approach, back from the jaw tips at the face
  // Flat pads on a face at 30 N slip at about 2 N m (mu 1.2, 28 mm out), under the 2.5 N m
  // set-point.
  double grip_force_n = 50.0;
  skill::ParameterSet
      turn_parameters;  // overrides for the Turn skill (torque, jam thresholds, ...)
};

enum class FaceTurnPhase { Approach, Grasp, Turn, Release };
inline constexpr std::array<FaceTurnPhase, 4> kFaceTurnPhases{
    FaceTurnPhase::Approach, FaceTurnPhase::Grasp, FaceTurnPhase::Turn, FaceTurnPhase::Release};
std::string_view to_string(FaceTurnPhase phase);

// One servo step: the wrench each arm applies on the cube, in its tool frame, after bias and
// gravity compensation (what its wrist F/T sensor says), and the phase the task was in.
struct FaceTurnSample {
  double t_s = 0.0;
  FaceTurnPhase phase = FaceTurnPhase::Approach;
  std::array<effector::Wrench, 2> applied;  // by arm index
};

struct WrenchStats {
  double peak_force_n = 0.0;    // largest |F| at either wrist
  double rms_force_n = 0.0;     // RMS of |F| over both wrists and all samples
  double peak_torque_nm = 0.0;  // largest |T| at either wrist
};

struct FaceTurnResult {
  skill::Status status = skill::Status::Idle;
  std::string failure;  // the failure's cause chain, empty on success
  std::string summary;  // readable trace of the modes and edges
  std::vector<FaceTurnSample> samples;
  int wiggles = 0;  // wiggle-and-retry recoveries of a jam
  // Statistics of the samples in the given phases.
  [[nodiscard]] WrenchStats stats(std::initializer_list<FaceTurnPhase> phases) const;
};

// The task as an automaton (for inspection and export); throws std::invalid_argument naming the
// field at fault (axis not along the turner's approach, angle, joint 6 without room).
std::shared_ptr<skill::Automaton> face_turn_task(CellIo& io, const FaceTurnRequest& request);

// Builds and runs the task on io (io.initialize() is called first: no contact at the start);
// max_duration_s bounds the task and any release after a failure together.
FaceTurnResult turn_face(CellIo& io, const FaceTurnRequest& request, double max_duration_s = 40.0,
                         skill::TraceSink* trace = nullptr);

}  // namespace bimanip::skill::library
