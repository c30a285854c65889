#include "bimanip/agents/lock_step.hpp"

#include <fmt/format.h>

#include <chrono>

namespace bimanip::agents {

LockStep::LockStep(skill::library::CellIo& io, Task& task, LockStepOptions options)
    : options_(options), edp_(io), vsp_(edp_, log_), mp_(task, log_) {
  for (Arm arm : effector::kArms)
    ecps_[index(arm)] = std::make_unique<Ecp>(arm, io, log_, options_.servo_steps_per_macro);
}

const MpResult& LockStep::run() {
  const std::array<Ecp*, 2> ecps{ecps_[0].get(), ecps_[1].get()};
  const double t_end = edp_.time_s() + options_.max_sim_time_s;
  const auto wall_end =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(options_.max_wall_time_s);
  constexpr long long kWallCheckEvery = 50;  // macro-steps: 1 s of sim time
  while (!mp_.finished()) {
    const double t = edp_.time_s();
    if (t >= t_end) {
      mp_.abort(t, "budget",
                fmt::format("sim time budget of {:g} s spent", options_.max_sim_time_s));
      break;
    }
    if (options_.max_wall_time_s > 0 && macro_steps_ % kWallCheckEvery == 0 &&
        std::chrono::steady_clock::now() >= wall_end) {
      mp_.abort(t, "budget",
                fmt::format("wall time budget of {:g} s spent", options_.max_wall_time_s));
      break;
    }
    // An error no skill or task expected (the simulator's, a library's) ends the run named, so
    // that its outputs are written like those of any failed run.
    try {
      mp_.tick(t, ecps, vsp_);
      if (mp_.finished()) break;
      for (Ecp* e : ecps) e->tick(t, mp_.skill_reports);
      vsp_.tick(t, mp_.sense_reports);
      edp_.advance(options_.servo_steps_per_macro);
    } catch (const std::exception& e) {
      mp_.abort(t, "exception", e.what());
      break;
    }
    ++macro_steps_;
  }
  return mp_.result();
}

}  // namespace bimanip::agents
