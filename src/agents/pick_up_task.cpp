#include "bimanip/agents/pick_up_task.hpp"

#include <fmt/format.h>

namespace bimanip::agents {

PickUpTask::PickUpTask(skill::library::CellIo& io, PickUpTaskConfig config)
    : io_(&io), config_(std::move(config)) {}

PickUpTask::~PickUpTask() = default;

void PickUpTask::stage(StageRecord r) {
  if (config_.print) config_.print(stage_line(r));
  report_.stages.push_back(std::move(r));
}

void PickUpTask::after_find(const PhaseOutcome& last) {
  const VisionResult& v = last.senses.at(0).result;
  if (!v.ok || !v.T_world_cube)
    throw TaskFailure("find", "cube_on_table", "global camera: " + v.detail);
  report_.found = v.T_world_cube->translation();
  const Eigen::Vector3d& p = *report_.found;
  views_ = config_.refine_views(p);
  if (views_.empty())
    throw TaskFailure("find", "view_in_reach",
                      fmt::format("no arm's eye camera reaches a view of the cube at ({:.3f}, "
                                  "{:.3f}, {:.3f}) m",
                                  p.x(), p.y(), p.z()));
  t_refine_start_ = last.t_end_s;
  stage({"find", last.t_start_s, last.t_end_s, true,
         fmt::format("global camera: the cube at ({:.3f}, {:.3f}, {:.3f}) m on the table; {}; "
                     "{} looks closer",
                     p.x(), p.y(), p.z(), v.detail, views_.front().camera)});
}

bool PickUpTask::after_refine(const PhaseOutcome& last) {
  const VisionResult& v = last.senses.at(0).result;
  const ViewPoint& view = views_[view_];
  if (!v.ok || !v.T_world_cube) {
    refusals_ += fmt::format("{}view {} ({}): {}", refusals_.empty() ? "" : "; ", view_ + 1,
                             view.camera, v.detail);
    if (++view_ < views_.size()) return false;
    throw TaskFailure("refine", "cube_localized",
                      fmt::format("no close view gave the cube's pose: {}", refusals_));
  }
  report_.refined = *v.T_world_cube;
  report_.refine_camera = view.camera;
  const Eigen::Vector3d p = v.T_world_cube->translation();
  stage({"refine", t_refine_start_, last.t_end_s, true,
         fmt::format("{} camera: the cube at ({:.4f}, {:.4f}, {:.4f}) m, {:.1f} mm from the "
                     "global camera's; {}{}",
                     view.camera, p.x(), p.y(), p.z(), 1000 * (p - *report_.found).norm(), v.detail,
                     refusals_.empty() ? ""
                                       : fmt::format(" (view {} of {}; {})", view_ + 1,
                                                     views_.size(), refusals_))});
  // From the close view the pick-up goes on; at its end the arm goes back where it started.
  try {
    report_.plan = config_.plan(*v.T_world_cube, parked_);
  } catch (const task::PickUpError& e) {
    throw TaskFailure("pick up", "pick_up_reachable", e.what());
  }
  execution_ = std::make_unique<PlanExecution>(*io_, report_.plan->steps, config_.execution);
  t_pick_start_ = last.t_end_s;
  return true;
}

std::optional<Phase> PickUpTask::next(const PhaseOutcome* last) {
  switch (step_) {
    case Step::Start: {
      parked_ = {io_->hardware().read(Arm::A1).joints.position,
                 io_->hardware().read(Arm::A2).joints.position};
      step_ = Step::Finding;
      Phase p{"find", "global camera", {}, {}};
      p.senses.push_back(SenseCommand{0, "global", "find", config_.find});
      return p;
    }
    case Step::Finding:
      after_find(*last);
      step_ = Step::Viewing;
      return views_phase(io_->cell(), "refine", "to the close view", {views_[view_]});
    case Step::Viewing: {
      step_ = Step::Refining;
      Phase p{"refine", views_[view_].camera + " camera", {}, {}};
      p.senses.push_back(SenseCommand{0, views_[view_].camera, "refine", config_.refine});
      return p;
    }
    case Step::Refining:
      if (!after_refine(*last)) {  // the next view: an arm that changes parks first
        step_ = Step::Viewing;
        std::vector<ViewPoint> moves{views_[view_]};
        const ViewPoint& before = views_[view_ - 1];
        if (before.arm != views_[view_].arm)
          moves.push_back({before.camera, before.arm, parked_[index(before.arm)], {}});
        return views_phase(io_->cell(), "refine", "to the next close view", moves);
      }
      step_ = Step::Executing;
      last = nullptr;
      [[fallthrough]];
    case Step::Executing:
      if (auto p = execution_->next(last)) {
        p->stage = "pick up";
        return p;
      }
      report_.looks = execution_->looks();
      stage({"pick up", t_pick_start_, last ? last->t_end_s : t_pick_start_, true,
             fmt::format(
                 "{} took the cube ({} from above), put it on the post in orientation "
                 "{}; {}",
                 effector::name(report_.plan->arm), task::grasp_name(report_.plan->grasp),
                 report_.plan->orientation,
                 report_.looks.servo_settled > 0
                     ? fmt::format("its visual servo settled in {:.2f} s", report_.looks.servo_s)
                 : report_.looks.sighted > 0 ? "its look sighted the cube"
                                             : "its look did not sight the cube")});
      // What the hands measured here was in the picking arm's frame: the run's localize on the
      // post starts the offsets afresh.
      io_->forget_frame_offsets();
      step_ = Step::Done;
      return std::nullopt;
    case Step::Done:
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace bimanip::agents
