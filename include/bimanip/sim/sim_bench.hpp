#pragma once
// Throughput figures of the simulated cell, shared by bench/bench_sim and `bimanip bench sim`.
// Physics figures use this thread's CPU time (one core, independent of other load on the
// machine); rendering uses wall-clock time (Mesa's llvmpipe renders with its own threads).

#include <string>

#include "bimanip/robot/arm_model.hpp"

namespace bimanip::sim {

struct SimBenchFigures {
  double servo_period_s = 0.0;
  // Both arms tracking sinusoidal joint references, grippers open, the cube on its pedestal.
  double free_motion_steps_per_s = 0.0;
  double free_motion_x_realtime = 0.0;
  // Both grippers closed on the cube (4 pads in contact) while arm 2 turns the R layer.
  double turn_steps_per_s = 0.0;
  double turn_x_realtime = 0.0;
  int turn_contacts = 0;
  int turn_constraint_rows = 0;
  bool turn_completed = false;
  // 640x480 frames per second (0 when rendering was skipped).
  int image_width = 640, image_height = 480;
  double render_fps_global = 0.0;
  double render_fps_eye = 0.0;
};

SimBenchFigures run_sim_bench(const robot::CellModel& model, bool render, int free_steps = 2000,
                              int frames = 30);

std::string to_json(const SimBenchFigures& f);

}  // namespace bimanip::sim
