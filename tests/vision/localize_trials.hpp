#pragma once
// Runs Localize on seeded random rendered scenes and tallies the outcome.

#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "bimanip/vision/cube_localizer.hpp"
#include "scenes.hpp"

namespace bimanip::vision::test {

struct LocalizeTally {
  int trials = 0, found = 0, failures_reported = 0, one_face_views = 0, wrong = 0;
  int faces_seen = 0, facelets_read = 0, facelets_unread = 0, facelets_wrong = 0;
  double max_position_mm = 0, max_angle_deg = 0;
};

// A found pose is wrong if it is off by more than 2 mm or 1° or any seen facelet is misread.
inline LocalizeTally run_localize_trials(int trials, std::uint64_t seed, bool verbose) {
  std::mt19937_64 rng(seed);
  LocalizeTally t;
  for (int i = 0; i < trials; ++i) {
    const LocalizeScene s = random_localize_scene(rng);
    const cv::Mat img =
        render_cube(s.scene, RenderOptions::random(seed * 1000 + static_cast<std::uint64_t>(i)));
    const CubePose p = localize_cube(img, s.camera, s.scene.geometry);
    if (verbose && getenv("BIMANIP_VISION_DEBUG"))
      cv::imwrite("/tmp/loc" + std::to_string(i) + ".png",
                  draw_face_grids(img, detect_face_grids(img)));
    ++t.trials;
    if (!p.found) {
      ++t.failures_reported;
      // Faces turned at most ~70° from the camera: a view with one of them only is ambiguous.
      if (visible_faces(s.scene.T_camera_cube, s.scene.geometry, 0.34).size() < 2)
        ++t.one_face_views;
      if (verbose) std::printf("trial %d: %s\n", i, p.failure.c_str());
      continue;
    }
    ++t.found;
    const double dp = 1e3 * (p.T_world_cube.translation() - s.T_world_cube.translation()).norm();
    const double da =
        Eigen::AngleAxisd(p.T_world_cube.linear().transpose() * s.T_world_cube.linear()).angle() *
        180.0 / M_PI;
    int misread = 0;
    for (const SeenFace& f : p.faces) {
      ++t.faces_seen;
      for (int k = 0; k < 9; ++k) {
        if (f.facelets[k] == '?') {
          ++t.facelets_unread;
          continue;
        }
        ++t.facelets_read;
        const auto shown = s.scene.facelet_faces[cube::face_ordinal(f.face) * 9 + k];
        misread += f.facelets[k] != "URFDLB"[shown] ? 1 : 0;
      }
    }
    t.facelets_wrong += misread;
    t.max_position_mm = std::max(t.max_position_mm, dp);
    t.max_angle_deg = std::max(t.max_angle_deg, da);
    if (dp > 2.0 || da > 1.0 || misread > 0) {
      ++t.wrong;
      if (verbose)
        std::printf("trial %d: WRONG %.2f mm %.2f deg, %d facelets misread, rms %.2f\n", i, dp, da,
                    misread, p.rms_px);
    }
  }
  std::printf(
      "localize: %d trials, %d found, %d failures reported (%d of them views with one face within "
      "70°), %d wrong; %d faces, %d facelets read, "
      "%d misread, %d not seen "
      "whole; max error %.2f mm %.3f deg\n",
      t.trials, t.found, t.failures_reported, t.one_face_views, t.wrong, t.faces_seen,
      t.facelets_read, t.facelets_wrong, t.facelets_unread, t.max_position_mm, t.max_angle_deg);
  return t;
}

}  // namespace bimanip::vision::test
