#pragma once
// The MP's task that brings a cube lying on the table to the handling pose, before CubeTask's
// localize on the post: Localize in two steps, then the pick-up's skills (task/pick_up.hpp).
// 1. find: the global camera, the whole table in view, gives the cube's position (about a
//    centimetre; vision/table_cube_finder.hpp);
// 2. refine: the arm that will take it brings its eye-in-hand camera 0.3 m from there, two or
//    three faces in view, and the sticker grids give its pose (about 2 mm and 1 degree);
// 3. pick up: that arm's Reach (its look before the approach sights the cube again), Grasp,
//    Transfer to the post and Release, run by PlanExecution like the plans' steps.

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bimanip/agents/plan_execution.hpp"
#include "bimanip/agents/stage_record.hpp"
#include "bimanip/agents/view_point.hpp"
#include "bimanip/task/pick_up.hpp"

namespace bimanip::agents {

struct PickUpTaskConfig {
  VisionJob find;    // global camera image -> the cube's position on the table (no rotation)
  VisionJob refine;  // eye-in-hand image -> the cube's pose
  // The eye-in-hand views of a cube found at a position, in the order to try them (the arm that
  // will take it first): a view whose image gives no pose (too few stickers seen, too slanted)
  // is followed by the next. Empty: no arm's eye reaches a view of it.
  std::function<std::vector<ViewPoint>(const Eigen::Vector3d& found)> refine_views;
  // The pick-up's steps for the refined pose, both arms where they are (throws
  // task::PickUpError: the run fails naming it).
  std::function<task::PickUpPlan(const Eigen::Isometry3d& T_world_cube,
                                 const std::array<effector::JointVector, 2>& q_now)>
      plan;
  PlanExecutionOptions execution;
  std::function<void(const std::string&)> print;  // one line per stage
};

struct PickUpReport {
  std::vector<StageRecord> stages;
  std::optional<Eigen::Vector3d> found;      // the global camera's position
  std::optional<Eigen::Isometry3d> refined;  // the eye-in-hand camera's pose
  std::optional<task::PickUpPlan> plan;
  std::string refine_camera;
  LookCounts looks;  // the pick-up Reach's look and visual servo
};

class PickUpTask final : public Task {
 public:
  PickUpTask(skill::library::CellIo& io, PickUpTaskConfig config);
  ~PickUpTask() override;

  std::optional<Phase> next(const PhaseOutcome* last) override;
  [[nodiscard]] const PickUpReport& report() const { return report_; }

 private:
  enum class Step { Start, Finding, Viewing, Refining, Executing, Done };
  void after_find(const PhaseOutcome& last);
  bool after_refine(const PhaseOutcome& last);  // false: try the next view
  void stage(StageRecord r);

  skill::library::CellIo* io_;
  PickUpTaskConfig config_;
  Step step_ = Step::Start;
  std::array<effector::JointVector, 2> parked_{};  // where the arms stood at the start
  std::vector<ViewPoint> views_;
  std::size_t view_ = 0;  // the one in use
  std::string refusals_;  // why the views before it gave no pose
  std::unique_ptr<PlanExecution> execution_;
  double t_refine_start_ = 0.0, t_pick_start_ = 0.0;
  PickUpReport report_;
};

}  // namespace bimanip::agents
