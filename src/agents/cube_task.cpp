#include "bimanip/agents/cube_task.hpp"

#include <fmt/format.h>

#include <limits>

#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/cube/move.hpp"
#include "bimanip/task/plan_output.hpp"
#include "bimanip/task/plan_request.hpp"

namespace bimanip::agents {
namespace {

// The nine stickers of each face that `seen` shows ('?' not seen) all equal its centre.
std::pair<int, int> uniform_faces(const std::string& seen) {
  int faces = 0, uniform = 0;
  for (int f = 0; f < 6 && seen.size() == 54; ++f) {
    const std::string face = seen.substr(9 * static_cast<std::size_t>(f), 9);
    if (face.find_first_not_of('?') == std::string::npos) continue;
    ++faces;
    bool same = true;
    for (char c : face) same = same && (c == '?' || c == face[4]);
    uniform += same ? 1 : 0;
  }
  return {faces, uniform};
}

}  // namespace

CubeTask::CubeTask(skill::library::CellIo& io, task::PlannerConfig planner,
                   cube::TwoPhaseSolver& solver, CubeTaskConfig config)
    : io_(&io), planner_(std::move(planner)), solver_(&solver), config_(std::move(config)) {
  // The planner kept only grasps whose pre-grasp pose at this distance is reachable.
  config_.execution.pre_grasp_offset_m = planner_.pre_grasp_offset_m;
  config_.via.pre_grasp_offset_m = planner_.pre_grasp_offset_m;
  // A Reach that looks goes to the look pose first: its route ends there.
  config_.via.route_to_look_pose = config_.execution.look_before_grasp && io.localizer() != nullptr;
}

CubeTask::~CubeTask() = default;

void CubeTask::stage(StageRecord r) {
  if (config_.print) config_.print(stage_line(r));
  report_.stages.push_back(std::move(r));
}

std::vector<ViewPoint> CubeTask::first_views() const {
  std::vector<ViewPoint> views{config_.view};
  views.insert(views.end(), config_.other_views.begin(), config_.other_views.end());
  return views;
}

Phase CubeTask::view_phase(const std::string& stage) {
  return views_phase(io_->cell(), stage, "to the viewing poses", first_views());
}

Phase CubeTask::more_views_phase(bool back) {
  std::vector<ViewPoint> views;
  if (back) {  // to the first views' poses, where the plan starts from
    views = first_views();
    for (ViewPoint& v : views)
      for (const ViewPoint& m : more_views_)
        if (m.arm == v.arm) v.via.assign(m.via.rbegin(), m.via.rend());
  } else {
    views = more_views_;
  }
  return views_phase(io_->cell(), "identify",
                     back ? "back to the viewing poses" : "to the views from below", views);
}

Phase CubeTask::more_looks_phase() {
  Phase p{"identify", "", {}, {}};
  for (const ViewPoint& v : more_views_) {
    p.name += (p.name.empty() ? "" : ", ") + v.camera + " camera";
    p.senses.push_back(SenseCommand{0, v.camera, "identify", config_.read_view});
  }
  return p;
}

bool CubeTask::has_viewing_motion() const {
  bool any = false;
  for (const ViewPoint& v : first_views()) any = any || v.q.has_value();
  return any;
}

Phase CubeTask::look_phase(const std::string& stage, const std::string& job) {
  Phase p{stage, config_.view.camera + " camera", {}, {}};
  p.senses.push_back(SenseCommand{0, config_.view.camera, job,
                                  job == "look" && config_.look ? config_.look : config_.localize});
  for (const ViewPoint& v : config_.other_views) {
    p.name += ", " + v.camera + " camera";
    p.senses.push_back(SenseCommand{
        0, v.camera, job, job == "look" && config_.look ? config_.look : config_.read_view});
  }
  return p;
}

void CubeTask::after_localize(const PhaseOutcome& last) {
  const VisionResult& v = last.senses.at(0).result;
  if (!v.ok || !v.T_world_cube)
    throw TaskFailure("localize", "cube_found", config_.view.camera + " camera: " + v.detail);
  report_.localized = *v.T_world_cube;
  // The planner takes the cube where it was seen: the nearest of the 24 orientations, the measured
  // position and yaw (task::snap_start_pose).
  const task::SnappedStart start = task::snap_start_pose(*v.T_world_cube);
  report_.orientation = start.orientation;
  report_.localize_error_rad = start.residual_rad;
  report_.localize_error_m = (start.position - io_->cell().T_world_cube_home.translation()).norm();
  const Eigen::Vector3d& p = start.position;
  stage({"localize", last.t_start_s, last.t_end_s, true,
         fmt::format("cube at ({:.4f} {:.4f} {:.4f}) m, orientation {}, yaw {:+.2f} deg, "
                     "{:.1f} mm / {:.2f} deg from the handling pose, {}",
                     p.x(), p.y(), p.z(), report_.orientation, start.yaw_rad * 180 / M_PI,
                     1000 * report_.localize_error_m, report_.localize_error_rad * 180 / M_PI,
                     v.detail)});
  if (report_.localize_error_m > config_.home_tolerance_m ||
      report_.localize_error_rad > config_.home_tolerance_rad)
    throw TaskFailure(
        "localize", "at_handling_pose",
        fmt::format("the cube is {:.1f} mm / {:.2f} deg from the handling pose, beyond the "
                    "{:.1f} mm / {:.2f} deg the cell takes it from (home_tolerance)",
                    1000 * report_.localize_error_m, report_.localize_error_rad * 180 / M_PI,
                    1000 * config_.home_tolerance_m, config_.home_tolerance_rad * 180 / M_PI));
  set_up_planner(*v.T_world_cube);
  localize_seen_ = v.facelets;
}

void CubeTask::set_up_planner(const std::optional<Eigen::Isometry3d>& start_T_world_cube) {
  planner_.start_T_world_cube = start_T_world_cube;
  if (!start_T_world_cube) planner_.start_orientation = 0;
  setup_ = std::make_unique<task::PlannerSetup>(io_->cell(), planner_);
}

cube::CubieCube CubeTask::identified_state(double t_s, const std::string& seen) {
  std::string source;
  cube::CubieCube state;
  if (config_.read_cube) {
    const CubeReading& r = *report_.identify_reading;
    if (!r.ok) throw TaskFailure("identify", r.check, r.detail);
    try {
      state = cube::parse_facelets(r.facelets);
    } catch (const std::exception& e) {  // the resolver returns valid cubes only: a bug if here
      throw TaskFailure("identify", "valid_cube", r.facelets + ": " + e.what());
    }
    source = "the cameras: " + r.detail;
  } else {
    state = config_.identify();
    source = config_.identify_source;
  }
  report_.identified = cube::to_facelets(state);
  // The stickers the localizing camera named must agree with the state the solver gets.
  for (std::size_t i = 0; i < seen.size() && i < 54; ++i) {
    if (seen[i] == '?') continue;
    ++report_.visible_checked;
    report_.visible_agreed += seen[i] == report_.identified[i] ? 1 : 0;
  }
  stage({"identify", t_s, t_s, static_cast<bool>(config_.read_cube) || config_.identify_sensed,
         fmt::format("{} from {}; {} of {} facelets the localizing camera named agree",
                     report_.identified, source, report_.visible_agreed, report_.visible_checked)});
  if (report_.visible_agreed != report_.visible_checked)
    throw TaskFailure(
        "identify", "visible_facelets_agree",
        fmt::format("{} of {} facelets seen disagree with the identified state",
                    report_.visible_checked - report_.visible_agreed, report_.visible_checked));
  return state;
}

void CubeTask::identify_and_plan(double t_s, const std::string& seen) {
  const cube::CubieCube state = identified_state(t_s, seen);
  const bool solve = config_.given_moves.empty();
  if (solve && state.is_solved()) {  // nothing to plan or execute
    stage({"solve", t_s, t_s, false, "already solved"});
    execution_ =
        std::make_unique<PlanExecution>(*io_, std::vector<task::SkillStep>{}, config_.execution);
    t_execute_start_ = t_s;
    return;
  }
  effector::PerArm<task::JointVector> start;
  for (const Arm a : effector::kArms) start[a] = io_->hardware().read(a).joints.position;
  task::ExecutionTimes times = planner_.execution;
  // The MP runs routes during carries only with a transit checker (it checks them together).
  times.routes_during_carry =
      config_.execution.reach_during_carry && config_.execution.transit_checker != nullptr;
  if (config_.execution.post_lift_m <= 0) times.post_lift_s = 0.0;  // turned where it stands
  task::PlanRequest request;
  request.strategy = config_.strategy;
  // The candidates compared by the time the cell takes (their steps through their via-points),
  // not by the search's model of it; one whose poses the arms cannot reach comes last.
  request.executed_time = [&](const task::ManipulationPlan& p) {
    std::vector<task::SkillStep> steps = task::to_skills(setup_->cell(), p);
    try {
      task::add_via_points(io_->cell(), steps, config_.via);
    } catch (const task::ViaPointError&) {
      return std::numeric_limits<double>::infinity();
    }
    return task::estimate_execution(io_->cell().arms, steps, start, times).total_s;
  };
  if (solve) {
    // The solver's near-shortest solutions, each planned from the cube's orientation, the
    // fastest kept (also the way round a first solution the arms cannot start).
    request.cube = state;
    request.alternatives = config_.solver_alternatives;
    request.solver_max_nodes = config_.solver_max_nodes;
    request.solver_time_ms = config_.solver_time_cap_ms;
  } else {
    request.moves = config_.given_moves;
  }
  task::PlanResult plan = task::make_plan(*setup_, *solver_, request);
  report_.solution = plan.plan.feasible ? plan.plan.moves : plan.shortest;
  report_.solve_ms = plan.solver_ms;
  stage({"solve", t_s, t_s, false,
         solve ? fmt::format("{} ({} moves: the fastest plan of the solver's {} near-shortest "
                             "solutions, number {}, {:.1f} s faster than the shortest's ({} "
                             "moves); {:.1f} ms)",
                             cube::format_moves(report_.solution), report_.solution.size(),
                             plan.candidates, plan.chosen + 1,
                             plan.shortest_time_s - plan.chosen_time_s, plan.shortest.size(),
                             plan.planning_ms)
               : fmt::format("{} (given, not solved)", cube::format_moves(report_.solution))});
  if (!plan.plan.feasible)
    throw TaskFailure("plan", "feasible", "no feasible plan: " + plan.plan.reason);
  report_.plan_steps = static_cast<int>(plan.steps.size());
  try {
    task::add_via_points(io_->cell(), plan.steps, config_.via);
  } catch (const task::ViaPointError& e) {
    throw TaskFailure("plan", e.check(), e.what());
  }
  report_.plan_model_s = plan.plan.estimated_time_s;
  const task::ExecutionEstimate estimate =
      task::estimate_execution(io_->cell().arms, plan.steps, start, times);
  report_.plan_estimated_s = estimate.total_s;
  for (const auto& [kind, t] : estimate.by_skill_s)
    report_.plan_estimated_by_skill_s[std::string(task::skill_name(kind))] = t;
  report_.robot_time_estimated_s = t_s + report_.plan_estimated_s;
  report_.plan = task::plan_to_json(setup_->cell(), plan.plan, plan.steps);
  const auto counts = plan.plan.regrasps(setup_->cell());
  stage({"plan", t_s, t_s, false,
         fmt::format("{} skills, {} turns, estimated {:.1f} s, {} gripper closures, "
                     "transfers {}, full re-grasps {}, slides {}",
                     plan.steps.size(), plan.plan.moves.size(), report_.plan_estimated_s,
                     plan.plan.gripper_closures(), counts.transfer, counts.full, counts.slide)});
  execution_ = std::make_unique<PlanExecution>(*io_, plan.steps, config_.execution);
  execution_->on_turn([this](const TurnRecord& r) {
    if (config_.print)
      config_.print(fmt::format(
          "[{:8.3f} s] turn {:>2}   {:<3} {} joint6 {:+.1f} deg (planned {:+.1f}), peak turn "
          "torque {:.2f} N m, internal force {:.1f} N{}{}",
          r.t_end_s, r.index, r.move, effector::name(r.turner), r.measured_rad * 180 / M_PI,
          r.planned_rad * 180 / M_PI, r.peak_turn_torque_nm, r.peak_internal_force_n,
          r.jams_detected > 0
              ? fmt::format(", {} jams, {} recovered", r.jams_detected, r.jams_recovered)
              : "",
          r.confirmed ? "" : "  NOT CONFIRMED"));
  });
  t_execute_start_ = t_s;
}

void CubeTask::after_look(const PhaseOutcome& last) {
  // The faces the localizer named in any view: none, and the cube is not where it was put.
  std::string seen(54, '?');
  std::string detail;
  for (const SenseReport& s : last.senses) {
    if (!s.result.ok)
      detail += (detail.empty() ? "" : "; ") + s.camera + " camera: " + s.result.detail;
    for (std::size_t i = 0; i < 54 && i < s.result.facelets.size(); ++i)
      if (seen[i] == '?') seen[i] = s.result.facelets[i];
  }
  if (config_.read_cube) {
    CubeReading r = config_.read_cube("look");
    report_.final_vision_solved = r.ok && r.facelets == cube::to_facelets(cube::CubieCube());
    detail += (detail.empty() ? "" : "; ") +
              (r.ok ? fmt::format("read {}: {}, {}", r.facelets,
                                  *report_.final_vision_solved ? "solved" : "NOT solved", r.detail)
                    : fmt::format("not read ({}): {}", r.check, r.detail));
    report_.look_reading = std::move(r);
  }
  auto [faces, uniform] = uniform_faces(seen);
  report_.final_faces_seen = faces;
  report_.final_faces_uniform = uniform;
  report_.final_look = fmt::format("{} of {} faces seen one colour each{}{}", uniform, faces,
                                   detail.empty() ? "" : "; ", detail);
  stage({"look", last.t_start_s, last.t_end_s, true, report_.final_look});
  // Not one face of the cube where the last release put it: it is not there (dropped, or it fell
  // off its post), whatever the plan's steps reported.
  if (faces == 0)
    throw TaskFailure("look", "cube_seen",
                      "the final look sees no face of the cube where it was put down (" +
                          report_.final_look + ")");
}

std::optional<Phase> CubeTask::next(const PhaseOutcome* last) {
  if (last != nullptr) report_.skill_times.add(*last);
  switch (step_) {
    case Step::PickingUp:
      if (config_.pick_up != nullptr) {
        // Its stages are the report's first, kept as they end (a run that fails in the pick-up
        // keeps those before).
        std::optional<Phase> p;
        try {
          p = config_.pick_up->next(last);
        } catch (const TaskFailure&) {
          report_.stages = config_.pick_up->report().stages;
          throw;
        }
        report_.stages = config_.pick_up->report().stages;
        if (p) return p;
      }
      step_ = Step::Start;
      [[fallthrough]];
    case Step::Start:
      if (config_.assume_home) {
        stage({"localize", 0.0, 0.0, false,
               "skipped (--no-localize): the cube taken at the handling pose, orientation 0"});
        set_up_planner(std::nullopt);
        identify_and_plan(0.0, "");
        step_ = Step::Executing;
        return next(nullptr);
      }
      step_ = Step::Viewing;
      if (has_viewing_motion()) return view_phase("localize");
      [[fallthrough]];
    case Step::Viewing:
      step_ = Step::Localizing;
      return look_phase("localize", "localize");
    case Step::Localizing:
      after_localize(*last);
      if (config_.read_cube) {
        report_.identify_reading = config_.read_cube("identify");
        // The face on the post left open by the cube's constraints: seen from below, not guessed.
        const CubeReading& r = *report_.identify_reading;
        if (!r.ok && r.check != "cube_localized" && config_.more_views)
          more_views_ = config_.more_views();
        if (!r.ok && !more_views_.empty()) {
          stage({"identify", last->t_end_s, last->t_end_s, true,
                 fmt::format("not read from the first views ({}: {}); looking from below", r.check,
                             r.detail)});
          step_ = Step::ViewingMore;
          return more_views_phase(false);
        }
      }
      identify_and_plan(last->t_end_s, localize_seen_);
      step_ = Step::Executing;
      return next(nullptr);
    case Step::ViewingMore:
      step_ = Step::LookingMore;
      return more_looks_phase();
    case Step::LookingMore:
      report_.identify_reading = config_.read_cube("identify");
      step_ = Step::Returning;
      return more_views_phase(true);
    case Step::Returning:  // identify's time includes the way back
      identify_and_plan(last->t_end_s, localize_seen_);
      step_ = Step::Executing;
      last = nullptr;
      [[fallthrough]];
    case Step::Executing:
      if (auto p = execution_->next(last)) return p;
      stage({"execute", t_execute_start_, last ? last->t_end_s : t_execute_start_, true,
             fmt::format("{} skills, {} turns confirmed from sensors; reaches: {} sighted the "
                         "cube, {} unsighted ({} looks again)",
                         execution_->steps_planned(), execution_->turns().size(),
                         execution_->looks().sighted,
                         execution_->looks().not_sighted + execution_->looks().out_of_reach,
                         execution_->looks().looked_again)});
      step_ = Step::ToLook;
      if (config_.assume_home) return std::nullopt;
      if (has_viewing_motion()) return view_phase("look");
      [[fallthrough]];
    case Step::ToLook:
      step_ = Step::Looking;
      return look_phase("look", "look");
    case Step::Looking:
      after_look(*last);
      step_ = Step::Done;
      return std::nullopt;
    case Step::Done:
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace bimanip::agents
