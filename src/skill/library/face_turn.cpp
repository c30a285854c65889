#include "bimanip/skill/library/face_turn.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "bimanip/effector/per_arm.hpp"
#include "bimanip/robot/grasp.hpp"
#include "bimanip/skill/compose.hpp"
#include "bimanip/skill/executor.hpp"
#include "bimanip/skill/library/skill_definition.hpp"
#include "bimanip/skill/trace.hpp"

namespace bimanip::skill::library {
namespace {

using effector::other;
using skill::AutomatonPtr;

// Where Reach ends: the grasp pose backed off by the grasp type's insertion, jaw tips at the face.
Eigen::Isometry3d at_face(const CellIo& io, Arm arm, const HandGrasp& g) {
  const double insertion =
      grasp_insertion_m(g.type, io.cell().cube_size_m, io.cell().arms[index(arm)].gripper);
  return g.T_world_tool * Eigen::Translation3d(0, 0, -insertion);
}

// The turn angle about the turner's tool z, from the plan's axis and angle.
double tool_angle(const FaceTurnRequest& r) {
  if (!(r.axis_world.norm() > 1e-9) || !r.axis_world.allFinite())
    throw std::invalid_argument("face turn: axis_world is zero or not finite");
  const Eigen::Vector3d z = r.turner_grasp.T_world_tool.linear().col(2);
  const double c = z.dot(r.axis_world.normalized());
  if (std::abs(c) < std::cos(5.0 * std::numbers::pi / 180)) {
    throw std::invalid_argument(fmt::format(
        "face turn: axis_world ({:.3f}, {:.3f}, {:.3f}) is {:.1f} deg off {}'s approach axis",
        r.axis_world.x(), r.axis_world.y(), r.axis_world.z(),
        std::acos(std::min(1.0, std::abs(c))) * 180 / std::numbers::pi, effector::name(r.turner)));
  }
  return c > 0 ? r.angle_rad : -r.angle_rad;
}

// Joint 6 turns the layer: it needs the angle's room from where the IK puts it at the grasp.
void check_roll_room(CellIo& io, const FaceTurnRequest& r, double angle) {
  const auto& kin = io.controller(r.turner).kinematics();
  robot::IkFailure failure{};
  const auto q =
      kin.inverse_nearest(io.T_world_base(r.turner).inverse() * r.turner_grasp.T_world_tool,
                          io.hardware().read(r.turner).joints.position, &failure);
  if (!q) {
    throw std::invalid_argument(fmt::format("face turn: {} cannot reach its grasp: {}",
                                            effector::name(r.turner), failure.message));
  }
  const robot::JointModel& j6 = kin.model().joints[5];
  const double end = (*q)[5] + angle;
  if (end < j6.lower_rad || end > j6.upper_rad) {
    throw std::invalid_argument(fmt::format(
        "face turn: {}'s joint6 would end at {:.1f} deg, outside its limits [{:.1f}, {:.1f}] deg",
        effector::name(r.turner), end * 180 / std::numbers::pi,
        j6.lower_rad * 180 / std::numbers::pi, j6.upper_rad * 180 / std::numbers::pi));
  }
}

AutomatonPtr reach(CellIo& io, Arm arm, const HandGrasp& g, double back) {
  return find_skill("reach").build(
      io, arm, ParameterSet().set("goal", at_face(io, arm, g)).set("approach_distance_m", back));
}

AutomatonPtr grasp(CellIo& io, Arm arm, const HandGrasp& g, double force, bool compliant) {
  // As wide as the jaws open (less a margin): the grooves must take an edge off its planned place.
  const double preshape = io.cell().arms[index(arm)].gripper.max_width_m - 0.005;
  return find_skill("grasp").build(io, arm,
                                   ParameterSet()
                                       .set("preshape_width_m", preshape)
                                       .set("grasp_type", std::string(robot::to_string(g.type)))
                                       .set("insert", true)
                                       .set("grip_force_n", force)
                                       .set("compliant", compliant));
}

FaceTurnPhase phase_of(const std::vector<std::string>& active) {
  auto any = [&](const char* part) {
    for (const auto& m : active) {
      if (m.find(part) != std::string::npos) return true;
    }
    return false;
  };
  if (any(".turn:")) return FaceTurnPhase::Turn;
  if (any(".release:")) return FaceTurnPhase::Release;
  if (any(".grasp:")) return FaceTurnPhase::Grasp;
  return FaceTurnPhase::Approach;
}

// Forwards to CellIo and records the wrenches of every servo step.
class RecordingEnvironment final : public skill::Environment {
 public:
  RecordingEnvironment(CellIo& io, std::vector<FaceTurnSample>& out) : io_(io), out_(out) {}
  void sense(skill::State& x) override { io_.sense(x); }
  void servo_step() override {
    io_.servo_step();
    FaceTurnSample s;
    s.t_s = io_.hardware().time_s();
    s.phase = phase;
    for (Arm a : effector::kArms) s.applied[index(a)] = io_.controller(a).applied_wrench_tool();
    out_.push_back(s);
  }
  [[nodiscard]] double servo_period_s() const override { return io_.servo_period_s(); }
  [[nodiscard]] double time_s() const { return io_.hardware().time_s(); }
  FaceTurnPhase phase = FaceTurnPhase::Approach;

 private:
  CellIo& io_;
  std::vector<FaceTurnSample>& out_;
};

// Steps until the task ends or the cell's clock reaches t_end, tagging samples by phase.
void run_until_done(skill::Executor& ex, RecordingEnvironment& env, double t_end) {
  ex.start();
  while (!skill::is_terminal(ex.status()) && env.time_s() < t_end) {
    env.phase = phase_of(ex.active_modes());
    ex.step();
  }
}

class TeeTrace final : public skill::TraceSink {
 public:
  explicit TeeTrace(skill::TraceSink* next) : next_(next) {}
  void record(const skill::TraceEvent& e) override {
    memory.record(e);
    if (next_ != nullptr) next_->record(e);
  }
  skill::MemoryTrace memory;

 private:
  skill::TraceSink* next_;
};

}  // namespace

std::string_view to_string(FaceTurnPhase phase) {
  switch (phase) {
    case FaceTurnPhase::Approach:
      return "approach";
    case FaceTurnPhase::Grasp:
      return "grasp";
    case FaceTurnPhase::Turn:
      return "turn";
    case FaceTurnPhase::Release:
      return "release";
  }
  return "?";
}

WrenchStats FaceTurnResult::stats(std::initializer_list<FaceTurnPhase> phases) const {
  WrenchStats w;
  double sum_sq = 0;
  long n = 0;
  for (const FaceTurnSample& s : samples) {
    if (std::find(phases.begin(), phases.end(), s.phase) == phases.end()) continue;
    for (const effector::Wrench& a : s.applied) {
      const double f = a.force.norm();
      w.peak_force_n = std::max(w.peak_force_n, f);
      w.peak_torque_nm = std::max(w.peak_torque_nm, a.torque.norm());
      sum_sq += f * f;
      ++n;
    }
  }
  w.rms_force_n = n > 0 ? std::sqrt(sum_sq / n) : 0.0;
  return w;
}

HandGrasp flat_grasp(const robot::CellModel& cell, const Eigen::Isometry3d& T_world_cube,
                     robot::GraspType type, const Eigen::Vector3d& approach_cube,
                     const Eigen::Vector3d& closing_cube) {
  const robot::GripperModel& gm = cell.arms[0].gripper;
  const Eigen::Vector3d z = approach_cube.normalized();
  const Eigen::Vector3d y = (closing_cube - closing_cube.dot(z) * z).normalized();
  if (!z.allFinite() || !y.allFinite())
    throw std::invalid_argument("flat_grasp: approach and closing directions must be independent");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << y.cross(z), y, z;
  const double insertion = grasp_insertion_m(type, cell.cube_size_m, gm);
  T.translation() = -z * (0.5 * cell.cube_size_m - insertion + 0.5 * gm.jaw_depth_m);
  return {T_world_cube * T, type};
}

HandGrasp diagonal_grasp(const robot::CellModel& cell, const Eigen::Isometry3d& T_world_cube,
                         const robot::GraspId& id) {
  const robot::Grasp g = robot::make_grasp(id, robot::GraspGeometry(cell));
  return {T_world_cube * g.T_cube_feature, id.type};
}

std::shared_ptr<skill::Automaton> face_turn_task(CellIo& io, const FaceTurnRequest& r) {
  const double angle = tool_angle(r);
  check_roll_room(io, r, angle);
  const Arm h = other(r.turner), t = r.turner;
  const bool rigid = r.control == TurnControl::Position;
  skill::ParameterSet turn = r.turn_parameters;
  turn.set("angle_rad", angle).set("control", std::string(rigid ? "position" : "position_force"));
  turn.set("holder", std::string(effector::name(h)));
  if (rigid) turn.set("follow_plan", true).set("planned_start", r.turner_grasp.T_world_tool);
  // Slot order of parallel_phases is (arm1, arm2).
  auto pair = [&](AutomatonPtr holder, AutomatonPtr turner) {
    return h == Arm::A1 ? std::make_pair(holder, turner) : std::make_pair(turner, holder);
  };
  std::vector<std::pair<AutomatonPtr, AutomatonPtr>> phases;
  const AutomatonPtr holder_reach =
      r.holder_is_holding ? nullptr : reach(io, h, r.holder, r.approach_distance_m);
  const AutomatonPtr holder_grasp =
      r.holder_is_holding ? nullptr : grasp(io, h, r.holder, r.grip_force_n, false);
  phases.push_back(pair(holder_reach, reach(io, t, r.turner_grasp, r.approach_distance_m)));
  // The holder closes first and rigidly; the turner then closes compliant, so closing the chain
  // does not load it (a rigid close cannot centre the coupled jaws on a cube that is not where
  // the model says: with 2 mm / 0.5 deg of base error it stalls on one pad).
  if (holder_grasp) phases.push_back(pair(holder_grasp, nullptr));
  phases.push_back(pair(nullptr, grasp(io, t, r.turner_grasp, r.grip_force_n, true)));
  phases.push_back(pair(nullptr, find_skill("turn").build(io, t, turn)));
  phases.push_back(pair(r.release_holder ? find_skill("release").build(io, h, {}) : nullptr,
                        find_skill("release").build(io, t, {})));
  return skill::parallel_phases(
      fmt::format("turn_face_{}_{:+.0f}deg", effector::name(t), angle * 180 / std::numbers::pi),
      phases);
}

FaceTurnResult turn_face(CellIo& io, const FaceTurnRequest& request, double max_duration_s,
                         skill::TraceSink* trace) {
  io.initialize();
  auto task = face_turn_task(io, request);
  FaceTurnResult result;
  RecordingEnvironment env(io, result.samples);
  TeeTrace tee(trace);
  skill::ExecutorOptions options;
  options.trace = &tee;
  const double t_end = io.hardware().time_s() + max_duration_s;
  skill::Executor ex(task, &env, options);
  run_until_done(ex, env, t_end);
  result.status = ex.status();
  if (ex.failure() != nullptr) result.failure = ex.failure()->to_string();
  if (!skill::is_terminal(result.status))
    result.failure = fmt::format("face turn did not finish within {:g} s", max_duration_s);
  if (result.status == skill::Status::Failed && request.release_on_failure) {
    // Let go with both hands so the cell is left open; the outcome stays the failure.
    auto release = skill::parallel_phases("release_after_failure",
                                          {{find_skill("release").build(io, Arm::A1, {}),
                                            find_skill("release").build(io, Arm::A2, {})}});
    skill::Executor rex(release, &env, options);
    run_until_done(rex, env, t_end);
  }
  for (const skill::TraceEvent& e : tee.memory.events()) {
    if (e.kind == skill::TraceEvent::Kind::Edge && e.mode == "rotate" && e.to == "wiggle")
      ++result.wiggles;
  }
  result.summary = skill::summarize(tee.memory.events());
  return result;
}

}  // namespace bimanip::skill::library
