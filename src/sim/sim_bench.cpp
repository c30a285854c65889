#include "bimanip/sim/sim_bench.hpp"

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "bimanip/common/clock.hpp"
#include "bimanip/sim/sim_cell.hpp"
#include "bimanip/sim/two_hand_turn.hpp"

namespace bimanip::sim {
namespace {

double free_motion_steps_per_s(const robot::CellModel& model, int steps) {
  SimCell cell(model, SimConfig{});
  const robot::JointVector q0 = (robot::JointVector() << 0.0, 0.1, 0.3, 0.0, 0.2, 0.0).finished();
  for (effector::Arm a : effector::kArms) cell.set_joint_positions(a, q0);
  const double w = 2 * M_PI * 0.5;
  const double t0 = common::thread_cpu_s();
  for (int i = 0; i < steps; ++i) {
    const double t = cell.time_s();
    for (effector::Arm a : effector::kArms) {
      effector::ArmCommand c;
      c.position = q0 + robot::JointVector::Constant(0.2 * std::sin(w * t));
      c.velocity = robot::JointVector::Constant(0.2 * w * std::cos(w * t));
      cell.write(a, c);
    }
    cell.step();
  }
  return steps / (common::thread_cpu_s() - t0);
}

double render_fps(SimCell& cell, const char* camera, int frames) {
  cell.capture(camera);  // the first frame builds the GL context
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) cell.capture(camera);
  return frames / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

SimBenchFigures run_sim_bench(const robot::CellModel& model, bool render, int free_steps,
                              int frames) {
  SimBenchFigures f;
  {
    SimCell probe(model, SimConfig{});
    f.servo_period_s = probe.servo_period_s();
  }
  f.free_motion_steps_per_s = free_motion_steps_per_s(model, free_steps);
  f.free_motion_x_realtime = f.free_motion_steps_per_s * f.servo_period_s;

  SimCell cell(model, SimConfig{});
  const PositionTurnResult turn =
      position_controlled_turn(cell, plan_r_turn_grasp(model, model.T_world_cube_home));
  f.turn_steps_per_s = turn.turn_steps / turn.turn_cpu_s;
  f.turn_x_realtime = f.turn_steps_per_s * f.servo_period_s;
  f.turn_contacts = turn.contacts;
  f.turn_constraint_rows = turn.constraint_rows;
  f.turn_completed = turn.completed;
  if (render) {
    f.render_fps_global = render_fps(cell, "global", frames);
    f.render_fps_eye = render_fps(cell, "arm1_eye", frames);
  }
  return f;
}

std::string to_json(const SimBenchFigures& f) {
  const nlohmann::json j = {
      {"servo_period_s", f.servo_period_s},
      {"free_motion",
       {{"steps_per_s", f.free_motion_steps_per_s}, {"x_realtime", f.free_motion_x_realtime}}},
      {"two_hand_turn",
       {{"steps_per_s", f.turn_steps_per_s},
        {"x_realtime", f.turn_x_realtime},
        {"contacts", f.turn_contacts},
        {"constraint_rows", f.turn_constraint_rows},
        {"completed", f.turn_completed}}},
      {"render",
       {{"width", f.image_width},
        {"height", f.image_height},
        {"fps_global", f.render_fps_global},
        {"fps_eye", f.render_fps_eye}}},
  };
  return j.dump(2);
}

}  // namespace bimanip::sim
