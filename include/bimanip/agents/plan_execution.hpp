#pragma once
// The MP's task for a manipulation plan (task::SkillStep list with its via-points,
// docs/plan-schema.md): each step is one phase running one skill of the library on its arm, sent
// as the skill's name and parameters. Reach opens the jaws, goes through the step's route and
// approaches to the jaw tips at the face; Grasp inserts and closes (compliant in x y z and about
// the approach axis when the other hand holds the cube, so closing the chain does not load it);
// Turn turns the layer under position-force control, torque-limited, the other hand holding (its
// jam recovery and its sensor confirmation are the Turn automaton's); Release opens compliant,
// retreats and leaves through the step's via-points; Transfer is a Move of the held cube along its
// carry path.

#include <array>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bimanip/agents/task.hpp"
#include "bimanip/effector/per_arm.hpp"
#include "bimanip/skill/library/cell_io.hpp"
#include "bimanip/task/skill_plan.hpp"

namespace bimanip::agents {

// A transit as the MP is about to send it (a carry, a Reach's route to its pre-grasp pose, or a
// Release's way out from the end of its retreat): the arm's joints and the plan's via-points, the
// other arm where it stands now (measured: the plan had it elsewhere, or moving), both jaws'
// measured openings, and where the cube is.
struct TransitQuery {
  enum class Cube { Carried, HeldByOther, Standing };
  Arm arm = Arm::A1;
  task::JointVector start = task::JointVector::Zero();
  std::vector<task::JointVector> via;
  task::JointVector other = task::JointVector::Zero();
  double jaw_width_m = 0.0;
  double other_jaw_width_m = 0.0;
  Cube cube = Cube::Standing;
  // Non-empty: the other arm moves at the same time, from `other` through these via-points (a
  // carry, the cube in its hand: HeldByOther), both paths starting together. The check is then of
  // the two timed paths against each other (the arms and the cube), never rerouted: `blocked`
  // says they would come too near at some moment, or too near it.
  std::vector<task::JointVector> other_via;
  // Carried or held: the cube in its holder's tool frame; standing: where it stands. A carry's
  // last via-point puts the cube down (its descent is checked against the other arm only).
  Eigen::Isometry3d T_tool_cube = Eigen::Isometry3d::Identity();
  // The carry (the mover's, or with other_via the other arm's) ends with its descent onto a
  // support (task::SkillStep::supported); between mid-air placements it has none.
  bool placing = true;
  Eigen::Isometry3d T_world_cube = Eigen::Isometry3d::Identity();
};
// The via-points to send, whether they are not the plan's, and what the check found (empty: the
// plan's path is clear). A blocked transit (it would hit something, and no way around it was
// found) is never sent: the run ends there, naming it.
struct TransitPath {
  std::vector<task::JointVector> via;
  std::string detail;
  bool rerouted = false;
  bool blocked = false;
};
using TransitChecker = std::function<TransitPath(const TransitQuery&)>;

struct PlanExecutionOptions {
  double pre_grasp_offset_m = 0.06;  // where the step's route ends (task::ViaPointOptions)
  double grip_force_n = 40.0;        // the jaws' force set-point
  double open_width_m = 0.105;       // 12 mm wider than the face diagonal the jaws close on
  // Wrist force that means an unexpected contact in a motion (free motions and carries measured
  // at most 4.9 N with the payload compensated, seeds 1 nominal and jammed).
  double max_contact_force_n = 15.0;
  // The Turn's torque set-point about the turn axis, 0.7 N m under the 2.5 N m limit: against a
  // jammed layer its regulation peaks 0.3-0.5 N m over it (2.47 N m at a 2 N m set-point, 2.09 at
  // 1.8: `campaign --fault-classes jams`, seeds 2 and 6).
  double turn_torque_nm = 1.8;
  double jam_torque_nm = 1.6;  // a stalled turn at this torque is a jam
  // The Turn's admittance damping about the axis: a free layer turns at (set-point - friction) /
  // damping. 1.5 (the skill's default) took 1.42 s a quarter turn, 1.0 takes 1.00 s, at the same
  // torque peaks (0.76 N m on seed 1) and internal forces (6.0 N).
  double turn_damping_nms = 1.0;
  // How far short of the goal the turner eases its jaws (the Turn's tolerance_rad; its default
  // 0.08). The layer's lock catches 2 degrees short of the quarter: at the 1.6 rad/s the damping
  // above turns a free layer, 0.08 left the jaws still closing on it when it snapped on the
  // cube-mechanics seed 1415 (7.2 N m on both wrists, twice in one run); 0.12 kept it at 0.85.
  double turn_ease_before_rad = 0.12;
  // What every turn must keep, peaks included, as the wrist sensors see it: the limits the runs'
  // turns are measured against (summary.png, the campaign), not set-points.
  double turn_torque_limit_nm = 2.5;
  double internal_force_limit_n = 15.0;
  // Checks each carry and each Reach's route against the other arm and the cube before it is sent
  // (none: sent as planned). The app gives one on the cell's planning scene (sim::PlanningScene).
  TransitChecker transit_checker;
  // Below the layers' break-away torque, so backing off frees a jam without turning the layer
  // back (cube.breakaway_torque_nm is 0.6 N m in config/cell.yaml's cube).
  double wiggle_torque_nm = 0.4;
  int jam_retries = 4;  // wiggle-and-retry attempts, then a re-seat of the grip...
  int jam_reseats = 3;  // ...this many times, before a jam ends the run
  // The Turn skill's control: "position_force" (the paper's: compliant in x y z, torque set-point
  // about the turn axis) or "position" (every axis position-controlled, the rigid baseline).
  std::string turn_control = "position_force";
  // The Turn's wrist also compliant about x and y. Off: with the grasps sighted, the axes agree
  // well enough, and the free wrist made some turns chatter at 15 Hz with 140 N between the hands
  // (seed 11: 143 N with it, 15 N without).
  bool turn_align_axis = false;
  // Reach sights the cube with the hand's eye camera before each approach (needs the CellIo's
  // localizer): half a degree of base error puts the hand 11 mm off at the cube.
  bool look_before_grasp = true;
  // Reach's look as a position-based visual servo that settles before the approach (the Reach
  // skill's `servo`): the pick-up from the table's. Off for the plans' reaches, whose cube the
  // hands have just put down where they measured it (a servo adds its settling to each).
  bool servo_before_grasp = false;
  // Reach's transit speed (m/s; its look and approach take their limits from it, the approach a
  // third of it). 0.15 was the skill's default; 0.3 saves about 1.2 s a Reach (issue 17).
  double reach_speed_mps = 0.3;
  // Its transit's, look's and approach's acceleration (m/s^2; the skill's defaults are twice the
  // speed and the speed per second). 1.2 saves about 0.6 s a Reach (seed 1: 41 Reaches, 103 ->
  // 79 arm-s), the free hand's wrist reading at most 5.4 N on the way (15 N is a contact).
  double reach_acceleration_mps2 = 1.2;
  // Reach's approach, at a third of its speed, is the last this much before the jaw tips reach
  // the face (the look poses and the route's end stay at pre_grasp_offset_m): its align or
  // transit goes diagonally to there, 2 cm clear of the cube.
  double reach_approach_m = 0.02;
  // Release's retreat, straight back from the cube with the jaws open (the skill's defaults are
  // 0.1 m/s and 0.5 m/s^2).
  double retreat_speed_mps = 0.3;
  double retreat_acceleration_mps2 = 1.2;
  // Grasp's insertion of the open jaws along the sighted approach (12 mm clear of the cube on
  // each side; the skill's defaults are 0.05 m/s and 0.2 m/s^2).
  double insert_speed_mps = 0.1;
  double insert_acceleration_mps2 = 0.5;
  // Grasp's squeeze: it holds once the pads press with this fraction of the grip force, and no
  // sooner than this after contact (the skill's default is 0.3 s by time alone). On seeds 1..20
  // every grasp's pads were there at 0.1 s: a Grasp 1.23 -> 1.03 s.
  double grasp_settle_s = 0.1;
  double grasp_settled_force_ratio = 0.95;
  double skill_timeout_s = 60.0;  // the ECP halts a skill after this much sim time
  // A turn about a horizontal axis on the post is made with the cube lifted this far off it and
  // set down after, both hands lifting (the holder position-controlled, the turner compliant):
  // the turned end layer's edges sweep 11.8 mm below the cube, and a cube 1.5 mm off-centre along
  // the axis has that layer over the 16 mm post (campaign seed 74: the layer levered the cube 10
  // mm up, 37 N between the hands). 0: turned where it stands.
  double post_lift_m = 0.015;
  // The plan schedules a Reach by the free arm during the other's carry: its route runs at the
  // same time as the carry when the checker finds the two timed paths clear of each other (then
  // the Reach starts at its route's end, and looks at the cube once it is placed). Off, or not
  // clear: after the carry, as before.
  bool reach_during_carry = true;
};

// How the Reaches' looks went over the run (edges of the Reach skill, counted): sighted; looked
// again from the next look pose after a capture found nothing; not found from any; no look pose
// in reach. The last two approach with the hand's last sighted correction.
struct LookCounts {
  int sighted = 0, looked_again = 0, not_sighted = 0, out_of_reach = 0;
  // Reaches whose visual servo settled (servo_before_grasp), their time from the first sighting
  // to settled, summed, and the longest.
  int servo_settled = 0;
  double servo_s = 0.0, servo_max_s = 0.0;
};

// What the sensors showed for one face turn (the controller's gravity-compensated wrenches).
struct TurnRecord {
  int index = 0;  // 1-based
  std::string move;
  Arm turner = Arm::A1;
  double planned_rad = 0.0;
  double measured_rad = 0.0;           // joint 6, end minus start
  double peak_turn_torque_nm = 0.0;    // largest |torque about the turn axis| at the turner
  double peak_internal_force_n = 0.0;  // largest |f1 - f2| / 2 (world), the squeeze of the chain
  double width_change_m = 0.0;         // the turner's jaw width, end minus start
  int jams_detected = 0, jams_recovered = 0;
  double t_start_s = 0.0, t_end_s = 0.0;
  bool confirmed = false;  // the Turn skill ended turned (its sensor guards held)
};

class PlanExecution final : public Task {
 public:
  PlanExecution(skill::library::CellIo& io, std::vector<task::SkillStep> steps,
                PlanExecutionOptions options = {});

  std::optional<Phase> next(const PhaseOutcome* last) override;
  // Feed every servo step (Edp::set_sampler): the turn's wrench peaks.
  void sample(const effector::CellHardware& hw);

  [[nodiscard]] const std::vector<TurnRecord>& turns() const { return turns_; }
  [[nodiscard]] const LookCounts& looks() const { return looks_; }
  [[nodiscard]] int turns_planned() const { return turns_planned_; }
  [[nodiscard]] int steps_started() const { return static_cast<int>(next_step_); }
  [[nodiscard]] int steps_planned() const { return static_cast<int>(steps_.size()); }
  // Transits the checker sent another way than planned: carries, Reach routes, Release way-outs.
  [[nodiscard]] int carries_rerouted() const { return rerouted_[0]; }
  [[nodiscard]] int reaches_rerouted() const { return rerouted_[1]; }
  [[nodiscard]] int releases_rerouted() const { return rerouted_[2]; }
  // Reach routes run during the other arm's carry, and those the check kept for after it.
  [[nodiscard]] int routes_during_carry() const { return during_carry_[0]; }
  [[nodiscard]] int routes_after_carry() const { return during_carry_[1]; }
  // Called with one line per confirmed turn (for the run's console output).
  void on_turn(std::function<void(const TurnRecord&)> f) { on_turn_ = std::move(f); }

 private:
  Phase phase_for(const task::SkillStep& step);
  [[nodiscard]] SkillCommand command_for(const task::SkillStep& step) const;
  void count_looks(const PhaseOutcome& last);
  // Whether the planned path was clear (false: rerouted, or sent within the padding).
  bool check_transit(const task::SkillStep& step, Phase& p);
  void route_during_carry(const task::SkillStep& carry, Phase& p);
  [[nodiscard]] task::JointVector retreat_end(Arm arm, const task::JointVector& q) const;
  // The turn's phases: the cube lifted off the post (if it must be), turned, set down.
  [[nodiscard]] bool lifts_off_post(const task::SkillStep& step) const;
  [[nodiscard]] Phase post_lift(const task::SkillStep& step, bool down) const;
  void tally_turn(const PhaseOutcome& last);
  void end_turn(const PhaseOutcome& last);
  [[nodiscard]] std::string stage_of(const task::SkillStep& step) const;

  skill::library::CellIo* io_;
  std::vector<task::SkillStep> steps_;
  PlanExecutionOptions options_;
  std::size_t next_step_ = 0;
  int turns_planned_ = 0;
  int turns_begun_ = 0;
  std::vector<TurnRecord> turns_;
  bool in_turn_ = false;
  double q6_start_ = 0.0, width_start_ = 0.0;
  effector::PerArm<bool> holding_{{false, false}};  // by the plan: the arm's jaws hold the cube
  // By the plan: each arm's tool pose at the end of its last step.
  effector::PerArm<Eigen::Isometry3d> planned_tool_{
      {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()}};
  std::function<void(const TurnRecord&)> on_turn_;
  LookCounts looks_;
  std::array<int, 3> rerouted_{0, 0, 0};   // carries, reaches, releases
  std::deque<Phase> pending_;              // the rest of the step's phases
  std::array<int, 2> during_carry_{0, 0};  // Reach routes during the carry, after it
  bool route_sent_ = false;                // the next Reach's route ran during the carry
};

}  // namespace bimanip::agents
