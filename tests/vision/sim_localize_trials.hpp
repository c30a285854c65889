#pragma once
// Localize on MuJoCo renders of the cell: seeded random cube poses in the global camera's view,
// lighting and pixel noise from SimConfig's camera faults. Tallies found, reported failures and
// wrong results (a found pose off by more than 2 mm or 1°, or a seen facelet misread).

#include <cstdio>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "bimanip/vision/cube_localizer.hpp"
#include "bimanip/vision/image_conversion.hpp"
#include "sim_views.hpp"

namespace bimanip::vision::test {

struct SimLocalizeTally {
  int trials = 0, found = 0, failures_reported = 0, wrong = 0;
  int no_cube = 0;  // failures reported as "no cube found": not even a face of it was fitted
  int facelets_read = 0, facelets_wrong = 0;
  double max_position_mm = 0, max_angle_deg = 0;
  std::map<std::string, int> failure_kinds;  // the failure message up to its first ':'
};

inline Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

// Any orientation, within ±8 cm (x), ±5 cm (y, depth), ±5 cm (z) of the home pose (±3 cm each
// for the eye-in-hand view, whose field is 0.3 m across); light scaled 0.5-1.3, pixel noise 0-8.
inline SimView random_sim_view(std::uint64_t seed, bool eye_in_hand = false) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Matrix3d R = random_rotation(rng);
  const Eigen::Vector3d reach =
      eye_in_hand ? Eigen::Vector3d(0.03, 0.03, 0.03) : Eigen::Vector3d(0.08, 0.05, 0.05);
  const Eigen::Vector3d offset(reach.x() * u(rng), reach.y() * u(rng), reach.z() * u(rng));
  sim::CameraFault fault;
  fault.light_scale = 0.9 + 0.4 * u(rng);
  fault.noise_std = 4.0 + 4.0 * u(rng);
  if (const char* n = getenv("BIMANIP_SIM_NOISE")) fault.noise_std = std::atof(n);
  return render_sim_view(cube_at_home(R, offset), random_turns(rng), fault, seed, eye_in_hand);
}

inline SimLocalizeTally run_sim_localize_trials(int trials, std::uint64_t seed, bool verbose,
                                                bool eye_in_hand = false) {
  SimLocalizeTally t;
  for (int i = 0; i < trials; ++i) {
    const SimView v = random_sim_view(seed * 100000 + static_cast<std::uint64_t>(i), eye_in_hand);
    const cv::Mat bgr = to_bgr(v.image);
    const CubePose p = localize_cube(bgr, v.camera, sim_cube());
    if (getenv("BIMANIP_VISION_DEBUG"))
      cv::imwrite("/tmp/vis/simloc" + std::to_string(i) + ".png",
                  crop_to_cube(draw_face_grids(bgr, detect_face_grids(bgr)), v));
    ++t.trials;
    if (!p.found) {
      ++t.failures_reported;
      ++t.failure_kinds[p.failure.substr(0, p.failure.find(':'))];
      t.no_cube += p.failure.starts_with("no cube found") ? 1 : 0;
      if (verbose) std::printf("trial %d: %s\n", i, p.failure.c_str());
      continue;
    }
    ++t.found;
    const double dp =
        1e3 * (p.T_world_cube.translation() - v.truth.T_world_cube.translation()).norm();
    const double da =
        Eigen::AngleAxisd(p.T_world_cube.linear().transpose() * v.truth.T_world_cube.linear())
            .angle() *
        180.0 / M_PI;
    int misread = 0;
    for (const SeenFace& f : p.faces)
      for (int k = 0; k < 9; ++k) {
        if (f.facelets[k] == '?') continue;
        ++t.facelets_read;
        misread +=
            f.facelets[k] != v.truth.shown_facelets[cube::face_ordinal(f.face) * 9 + k] ? 1 : 0;
      }
    t.facelets_wrong += misread;
    t.max_position_mm = std::max(t.max_position_mm, dp);
    t.max_angle_deg = std::max(t.max_angle_deg, da);
    if (dp > 2.0 || da > 1.0 || misread > 0) {
      ++t.wrong;
      std::printf("trial %d: WRONG %.2f mm %.2f deg, %d facelets misread, rms %.2f px\n", i, dp, da,
                  misread, p.rms_px);
    } else if (verbose) {
      std::printf("trial %d: %.2f mm %.2f deg, %zu faces, rms %.2f px\n", i, dp, da, p.faces.size(),
                  p.rms_px);
    }
  }
  std::printf(
      "sim localize: %d trials, %d found, %d failures reported, %d wrong; %d facelets read, %d "
      "misread; max error %.2f mm %.3f deg\n",
      t.trials, t.found, t.failures_reported, t.wrong, t.facelets_read, t.facelets_wrong,
      t.max_position_mm, t.max_angle_deg);
  for (const auto& [kind, n] : t.failure_kinds) std::printf("  %d x %s\n", n, kind.c_str());
  return t;
}

}  // namespace bimanip::vision::test
