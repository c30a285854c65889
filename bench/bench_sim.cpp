// Simulated cell throughput (multiple of real time on one core) and 640x480 render rate.
// Usage: bench_sim [--no-render] [--json]
#include <cstdio>
#include <cstring>
#include <iostream>

#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/sim/sim_bench.hpp"

int main(int argc, char** argv) {
  bool render = true, json = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no-render") == 0)
      render = false;
    else if (std::strcmp(argv[i], "--json") == 0)
      json = true;
    else {
      std::fprintf(stderr, "bench_sim: unknown argument '%s' (use --no-render, --json)\n", argv[i]);
      return 2;
    }
  }
  const auto model = bimanip::robot::load_cell_model(bimanip::robot::default_cell_path());
  const bimanip::sim::SimBenchFigures f = bimanip::sim::run_sim_bench(model, render, 5000, 60);
  if (json) {
    std::cout << bimanip::sim::to_json(f) << '\n';
    return 0;
  }
  std::printf("servo period            %.4f s (one physics step per servo period)\n",
              f.servo_period_s);
  std::printf("free motion, both arms  %8.0f steps/s = %5.1fx real time (one core, CPU time)\n",
              f.free_motion_steps_per_s, f.free_motion_x_realtime);
  std::printf(
      "two-hand R turn         %8.0f steps/s = %5.1fx real time, %d contacts, %d rows, completed "
      "%s\n",
      f.turn_steps_per_s, f.turn_x_realtime, f.turn_contacts, f.turn_constraint_rows,
      f.turn_completed ? "yes" : "no");
  if (render) {
    std::printf("render %dx%d            global %.1f fps, eye-in-hand %.1f fps (wall clock)\n",
                f.image_width, f.image_height, f.render_fps_global, f.render_fps_eye);
  }
  return 0;
}
