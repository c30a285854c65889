#pragma once
// The MP's task of `bimanip run`: localize the cube from CubeTaskConfig::view's camera (in the run,
// arm1's eye-in-hand camera 0.3 m from the cube, three faces in view), identify its state from
// that view and the other views (arm2's eye from the other side: five faces in all), solve it,
// plan the two-arm skills, execute the plan (PlanExecution), and look at it again from all views.
// Stages are recorded with their sim times and whether they ran physically, so a report says
// exactly which parts of the chain used the cell's sensors.

#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bimanip/agents/pick_up_task.hpp"
#include "bimanip/agents/plan_execution.hpp"
#include "bimanip/agents/skill_times.hpp"
#include "bimanip/agents/stage_record.hpp"
#include "bimanip/agents/view_point.hpp"
#include "bimanip/cube/two_phase_solver.hpp"
#include "bimanip/task/execution_time.hpp"
#include "bimanip/task/planner_setup.hpp"
#include "bimanip/task/via_points.hpp"

namespace bimanip::agents {

// What the views of one stage read together: all 54 facelets (URFDLB, faces named by their centre
// colours) resolved under the cube's constraints, or why not.
struct CubeReading {
  bool ok = false;
  std::string facelets;   // ok: the reading
  std::string seen;       // the facelets a camera saw ('?': fixed by the cube's constraints alone)
  std::string check;      // !ok: the check that failed ("facelets_seen", "unambiguous", ...)
  std::string detail;     // views, facelets seen, margin; or why it failed
  nlohmann::json record;  // for the summary: the views and each facelet's resolution
};

struct CubeTaskConfig {
  VisionJob localize;  // image -> pose and the visible facelets (54, '?' unseen)
  VisionJob look;      // the final look, every view's (localize and read_view when empty)
  ViewPoint view;      // where localize and the final look take their image
  // The other views that identify and the final look take, at the same time as `view`'s (each
  // arm moves to its viewing pose in one phase), with `read_view` as their job.
  std::vector<ViewPoint> other_views;
  VisionJob read_view;
  // Where identify looks again when the first views leave the reading open (the face on the
  // post, which the cube's constraints do not always fix): the arms go there through their
  // via-points, take read_view's images, and come back to their first viewing poses. Asked once,
  // only when needed (the run plans these paths: no cost for the runs whose first views read).
  std::function<std::vector<ViewPoint>()> more_views;
  // The colours of every image taken since the last call, resolved together: the identify stage
  // ("identify") and the final look ("look"). When set, the solver gets only what it reads.
  std::function<CubeReading(const std::string& stage)> read_cube;
  // A cube that starts on the table: this task brings it to the post first (its stages are the
  // run's first), and the run goes on from the post as for a cube that starts there.
  PickUpTask* pick_up = nullptr;
  // Development only: skip localize and the final look, take the cube as standing at the
  // handling pose unrotated (reported as not physical).
  bool assume_home = false;
  std::string strategy = "optimal";  // the manipulation planner's (task::PlanRequest)
  // The optimal strategy plans this many of the solver's near-shortest solutions and executes the
  // fastest; the solver's budget for them is in search nodes, so a seed repeats on any machine
  // (about 0.1 s of one core; the wall-clock cap is for a machine far slower).
  int solver_alternatives = 8;
  long long solver_max_nodes = 1000000;
  double solver_time_cap_ms = 5000;
  // Turns to execute instead of the solver's solution (empty: solve).
  std::vector<cube::FaceTurn> given_moves;
  // Without read_cube (no cameras: tests, --no-localize), the state the solver gets and where it
  // comes from ("the applied scramble"), reported as not physical.
  std::function<cube::CubieCube()> identify;
  std::string identify_source;
  bool identify_sensed = false;
  // How far from the handling pose (the cell model's cube home) the cell takes the cube: the
  // planner plans the first grasps on the localized pose and puts the cube back there, on its
  // post; a cube localized farther is refused. The run is tested up to 5 mm / 3 degrees, seen
  // through the localizing arm's kinematics: its base off by 2 mm / 0.5 degree moves the cube
  // it sees by up to 13 mm (0.5 degree over the 1.3 m from its base), hence 20 mm. A cube put
  // on the post by the pick-up from the table stands up to 7.1 degrees off (its release on the
  // 16 mm post turns it: seeds 1..20 of --cube-pose random), and the runs from there solved
  // (seeds 2, 3, 16 at 6.0, 7.1, 6.4 degrees), hence 0.15 rad (8.6 degrees).
  double home_tolerance_m = 0.02;
  double home_tolerance_rad = 0.15;
  PlanExecutionOptions execution;
  task::ViaPointOptions via;                      // its pre_grasp_offset_m is the planner's
  std::function<void(const std::string&)> print;  // one line per stage and per turn
};

// clang-tidy 14 flags the implicit move constructor without naming a member that can throw;
// every member's move is noexcept.
// NOLINTNEXTLINE(bugprone-exception-escape)
struct CubeTaskReport {
  std::vector<StageRecord> stages;
  std::optional<Eigen::Isometry3d> localized;
  int orientation = -1;  // of the 24, nearest to the localized one
  // From the handling pose: the position, and the rotation from the nearest orientation.
  double localize_error_m = 0.0, localize_error_rad = 0.0;
  std::string identified;  // facelets the solver got
  int visible_checked = 0, visible_agreed = 0;
  std::optional<CubeReading> identify_reading, look_reading;  // what read_cube read
  std::vector<cube::FaceTurn> solution;
  double solve_ms = 0.0;
  int plan_steps = 0;
  // The plan's execution as estimated when planned (task::estimate_execution: one step at a time,
  // the motions timed through their via-points), the robot time that gives (identify's end plus
  // it), and the planner's own search model's figure (task::MotionTimeModel).
  double plan_estimated_s = 0.0, robot_time_estimated_s = 0.0, plan_model_s = 0.0;
  std::map<std::string, double> plan_estimated_by_skill_s;  // the estimate's parts ("Reach", ...)
  nlohmann::json plan;     // the executed plan (docs/plan-schema.md), null before planning
  std::string final_look;  // what the views' cameras saw after the last release
  int final_faces_uniform = 0, final_faces_seen = 0;
  // The final look read the cube whole (read_cube) and found it solved: vision's verdict.
  std::optional<bool> final_vision_solved;
  SkillTimes skill_times;  // every phase's skills, localize to the final look
};

class CubeTask final : public Task {
 public:
  // The planner is set up once the cube is localized: its start pose is the one seen.
  CubeTask(skill::library::CellIo& io, task::PlannerConfig planner, cube::TwoPhaseSolver& solver,
           CubeTaskConfig config);
  ~CubeTask() override;

  std::optional<Phase> next(const PhaseOutcome* last) override;
  void sample(const effector::CellHardware& hw) {
    if (execution_) execution_->sample(hw);
  }

  [[nodiscard]] const CubeTaskReport& report() const { return report_; }
  [[nodiscard]] const PlanExecution* execution() const { return execution_.get(); }

 private:
  enum class Step {
    PickingUp,
    Start,
    Viewing,
    Localizing,
    ViewingMore,
    LookingMore,
    Returning,
    Executing,
    ToLook,
    Looking,
    Done
  };
  [[nodiscard]] std::vector<ViewPoint> first_views() const;  // `view` and `other_views`
  Phase view_phase(const std::string& stage);
  Phase more_views_phase(bool back);
  Phase more_looks_phase();
  [[nodiscard]] bool has_viewing_motion() const;
  // The state the solver gets: read by the cameras (read_cube), else config_.identify.
  cube::CubieCube identified_state(double t_s, const std::string& seen);
  Phase look_phase(const std::string& stage, const std::string& job);
  void after_localize(const PhaseOutcome& last);
  // The planner from the cube's localized pose (nullopt: at the handling pose, orientation 0).
  void set_up_planner(const std::optional<Eigen::Isometry3d>& start_T_world_cube);
  void identify_and_plan(double t_s, const std::string& seen);
  void after_look(const PhaseOutcome& last);
  void stage(StageRecord r);

  skill::library::CellIo* io_;
  task::PlannerConfig planner_;
  cube::TwoPhaseSolver* solver_;
  CubeTaskConfig config_;
  Step step_ = Step::PickingUp;
  std::unique_ptr<task::PlannerSetup> setup_;
  std::unique_ptr<PlanExecution> execution_;
  double t_execute_start_ = 0.0;
  std::string localize_seen_;          // the facelets the localizing camera named
  std::vector<ViewPoint> more_views_;  // config_.more_views(), once asked
  CubeTaskReport report_;
};

}  // namespace bimanip::agents
