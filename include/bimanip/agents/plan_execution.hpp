#pragma once
// The MP's task for a manipulation plan (task::SkillStep list, docs/plan-schema.md): each step
// becomes a phase of joint motions and jaw actions on its arm. Reach opens the jaws and goes to a
// pre-grasp pose backed off along the approach; Grasp approaches to q_target and closes; Release
// opens and retracts along the approach; Transfer carries the cube to its placement; Turn moves
// the turner's joints to q_target while the other arm holds. After each Turn the turn is
// confirmed from sensors only: the turner's measured joint 6 moved by the planned angle, and its
// wrist torque about the approach rose past the layer's resistance (a gripper that slipped or a
// layer that did not move shows neither).

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bimanip/agents/task.hpp"
#include "bimanip/skill/library/cell_io.hpp"
#include "bimanip/task/skill_plan.hpp"

namespace bimanip::agents {

struct PlanExecutionOptions {
  // Reach first goes this far back along the approach (> 0): from far poses (home, the viewing
  // pose) a joint motion straight to the pre-grasp swings the open jaws through the cube. Release
  // (but for a slide) ends there too, out of the way of a carry by the other arm.
  double reach_far_m = 0.15;
  // Reach stops this far back along the approach (CubeTask: the planner's pre_grasp_offset).
  double pre_grasp_offset_m = 0.06;
  double carry_lift_m = 0.03;    // a Transfer leaves and arrives this much higher (clears supports)
  double grip_force_n = 40.0;    // the jaws' force limit while closing
  double min_pad_force_n = 4.0;  // each pad must press this hard before the grasp counts
  double open_width_m = 0.105;   // 12 mm wider than the face diagonal the jaws close on
  double motion_timeout_s = 20.0;
  double turn_angle_tolerance_rad = 0.05;  // measured joint 6 against the plan's angle
  double turn_min_torque_nm = 0.3;         // the turner must have felt the layer resist
  double turn_max_width_change_m = 0.003;  // more: the jaws slid over the cube
};

// What the sensors showed for one face turn.
struct TurnRecord {
  int index = 0;  // 1-based
  std::string move;
  Arm turner = Arm::A1;
  double planned_rad = 0.0;
  double measured_rad = 0.0;    // joint 6, end minus start
  double peak_torque_nm = 0.0;  // largest |wrist torque z| in F_s during the turn
  double width_change_m = 0.0;  // the turner's jaw width, end minus start
  double t_start_s = 0.0, t_end_s = 0.0;
  bool confirmed = false;
};

class PlanExecution final : public Task {
 public:
  PlanExecution(skill::library::CellIo& io, std::vector<task::SkillStep> steps,
                PlanExecutionOptions options = {});

  std::optional<Phase> next(const PhaseOutcome* last) override;
  // Feed every servo step (Edp::set_sampler): the turner's torque profile.
  void sample(const effector::CellHardware& hw);

  [[nodiscard]] const std::vector<TurnRecord>& turns() const { return turns_; }
  [[nodiscard]] int turns_planned() const { return turns_planned_; }
  [[nodiscard]] int steps_started() const { return static_cast<int>(next_step_); }
  [[nodiscard]] int steps_planned() const { return static_cast<int>(steps_.size()); }
  // Called with one line per confirmed turn (for the run's console output).
  void on_turn(std::function<void(const TurnRecord&)> f) { on_turn_ = std::move(f); }

 private:
  Phase phase_for(const task::SkillStep& step);
  void check_turn(double t_s);
  [[nodiscard]] std::string stage_of(const task::SkillStep& step) const;
  // IK of `T_world_tool` nearest `seed` for `arm`, or a TaskFailure naming `what`.
  [[nodiscard]] effector::JointVector solve(Arm arm, const Eigen::Isometry3d& T_world_tool,
                              const effector::JointVector& seed, const std::string& stage,
                              const std::string& what) const;
  [[nodiscard]] effector::JointVector backed_off(const task::SkillStep& step, const std::string& stage) const;
  void add_transfer(Phase& p, Arm arm, const task::SkillStep& step);
  void add_route(Phase& p, Arm arm, const task::SkillStep& step);
  ArmSkill motion(Arm arm, const effector::JointVector& q, const std::string& what);

  skill::library::CellIo* io_;
  std::vector<task::SkillStep> steps_;
  PlanExecutionOptions options_;
  std::size_t next_step_ = 0;
  int turns_planned_ = 0;
  int turns_begun_ = 0;
  std::vector<TurnRecord> turns_;
  bool in_turn_ = false;
  double q6_start_ = 0.0, width_start_ = 0.0;
  std::array<std::optional<task::SkillStep>, 2> last_step_;  // per arm, its previous step
  std::function<void(const TurnRecord&)> on_turn_;
};

}  // namespace bimanip::agents
