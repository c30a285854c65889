#pragma once
// `bimanip run` on the simulated cell: the MuJoCo world with a seeded scrambled cube, the
// processes (agents/) in lock-step running the cube task, and the run's outputs in a directory
// (events.jsonl, wrench.csv, truth.csv, summary.json, plan.json, view-N.ppm; a video if asked).

#include <cstdint>
#include <iosfwd>
#include <string>

namespace bimanip::app {

struct SimRunOptions {
  std::uint64_t seed = 2026;
  std::string cell_path;    // robot model (config/cell.yaml when empty)
  std::string config_path;  // sim config YAML (nominal when empty)
  std::string cube_pose;    // set_cube_pose's: "post", "random", "x y z roll pitch yaw" (m, rad)
  std::string faults_path;  // sim config YAML whose `faults` replace the config's
  std::string out_dir = "run-out";
  double max_sim_time_s = 900.0;
  double max_wall_time_s = 0.0;  // a hang's guard when positive
  int wrench_every = 5;          // servo steps between wrench.csv rows
  std::string moves;         // given: the cube is scrambled by their inverse and they are executed
  bool no_localize = false;  // development: skip localize (reported as not physical)
  std::string turn_control = "position_force";  // the Turn skill's: or "position" (rigid)
  std::string strategy = "optimal";  // the manipulation planner's: or "fixed" (the baseline)
  std::string video_path;            // an H.264 video of the run when set (app/run_video.hpp)
  double video_speed = 1.0;          // sim seconds per video second
  int video_width = 640, video_height = 360;
  bool terminal = false;  // the output is a terminal: a progress line rewritten in place
};

// Returns the exit code: 0 only if the cube ends solved (by the independent final check).
int run_simulated(const SimRunOptions& options, std::ostream& out);

}  // namespace bimanip::app
