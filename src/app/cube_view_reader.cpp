#include "app/cube_view_reader.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <stdexcept>

#include "app/ppm_image.hpp"
#include "bimanip/cube/facelet_cube.hpp"
#include "bimanip/vision/cube_localizer.hpp"
#include "bimanip/vision/image_conversion.hpp"

namespace bimanip::app {
namespace {

nlohmann::json position_json(const Eigen::Isometry3d& T) {
  return {T.translation().x(), T.translation().y(), T.translation().z()};
}

std::string named_facelets(const std::vector<int>& facelets) {
  std::vector<std::string> names;
  for (int i : facelets) names.push_back(cube::facelet_name(i));
  return fmt::format("{}", fmt::join(names, " "));
}

agents::CubeReading refused(std::string check, std::string detail) {
  agents::CubeReading r;
  r.check = std::move(check);
  r.detail = std::move(detail);
  return r;
}

}  // namespace

CubeViewReader::CubeViewReader(vision::CubeGeometry cube, std::filesystem::path dir,
                               RecordedImage recorded)
    : cube_(cube), dir_(std::move(dir)), recorded_(std::move(recorded)) {}

agents::VisionResult CubeViewReader::add(const effector::Image& image,
                                         const effector::CameraInfo& camera, bool any_orientation) {
  std::string file = recorded_ ? recorded_(camera.name) : "";
  if (file.empty()) {
    file = fmt::format("view-{}.ppm", ++images_);
    write_ppm(dir_ / file, image);
  }
  vision::LocalizeOptions o;
  if (auto it = seen_by_.find(camera.name); it != seen_by_.end())
    o.expected_T_world_cube = it->second;
  else
    o.expected_T_world_cube = first_;
  if (any_orientation) o.expected_gate_rad = M_PI;
  const cv::Mat bgr = vision::to_bgr(image);
  vision::CubePose p = vision::localize_cube(bgr, camera, cube_, o);
  bool smoothed = false;
  if (!p.found) {  // sensor noise can break a bright face's outlines: once more, smoothed
    vision::LocalizeOptions again = o;
    again.detector.smoothing_px = 1.0;
    if (vision::CubePose q = vision::localize_cube(bgr, camera, cube_, again); q.found) {
      p = std::move(q);
      smoothed = true;
    }
  }
  agents::VisionResult r;
  r.ok = p.found;
  r.confidence = p.confidence;
  nlohmann::json view = {{"image", file}, {"camera", camera.name}, {"found", p.found}};
  if (!p.found) {
    r.detail = p.failure;
    view["failure"] = p.failure;
    pending_.push_back(view);
    return r;
  }
  r.T_world_cube = p.T_world_cube;
  r.facelets.assign(54, '?');
  for (const vision::SeenFace& f : p.faces)
    for (int i = 0; i < 9; ++i)
      r.facelets[9 * static_cast<std::size_t>(cube::face_ordinal(f.face)) +
                 static_cast<std::size_t>(i)] = f.facelets[static_cast<std::size_t>(i)];
  r.detail = fmt::format("{} sticker centres, rms {:.2f} px, confidence {:.2f}{}", p.points,
                         p.rms_px, p.confidence, smoothed ? " (on the image smoothed)" : "");
  if (!first_) first_ = p.T_world_cube;
  seen_by_[camera.name] = p.T_world_cube;
  views_.push_back({image, camera, p.T_world_cube, {}});
  view["position_m"] = position_json(p.T_world_cube);
  view["localized"] = r.detail;
  pending_.push_back(view);
  return r;
}

agents::CubeReading CubeViewReader::read(const std::string& stage) {
  if (stage != stage_) {  // a new stage: the views of the last one are of another cube state
    views_.erase(views_.begin(), views_.begin() + static_cast<std::ptrdiff_t>(mark_));
    stage_ = stage;
  }
  mark_ = views_.size();
  nlohmann::json entry = {{"stage", stage}, {"views", pending_}};
  pending_ = nlohmann::json::array();
  const std::vector<vision::PosedView>& views = views_;
  agents::CubeReading r;
  if (views.empty()) {
    r = refused("cube_localized", "no camera localized the cube");
  } else {
    vision::PosedViewsOptions o;
    o.merge.max_unseen = kMaxUnseen;
    try {
      const vision::MergedColours m = vision::read_posed_views(views, cube_, o);
      std::string seen(54, '?');
      for (std::size_t i = 0; i < 54; ++i)
        if (m.view[i] >= 0 && !m.reading.facelets.empty()) seen[i] = m.reading.facelets[i];
      const std::string counts = fmt::format(
          "{} views, {} facelets seen, {} from the cube's constraints ({}), margin {:.1f}, mean "
          "colour distance {:.1f}",
          views.size(), 54 - m.unseen.size(), m.unseen.size(), named_facelets(m.unseen),
          m.reading.margin, m.reading.mean_distance);
      entry["status"] = vision::to_string(m.reading.status);
      entry["facelets"] = m.reading.facelets;
      entry["runner_up"] = m.reading.runner_up;
      entry["margin"] = m.reading.margin;
      entry["mean_colour_distance"] = m.reading.mean_distance;
      entry["facelets_seen"] = 54 - m.unseen.size();
      entry["inferred"] = named_facelets(m.unseen);
      entry["seen"] = seen;
      if (m.reading.status == vision::ReadingStatus::Ok) {
        r.ok = true;
        r.facelets = m.reading.facelets;
        r.seen = seen;
        r.detail = counts;
      } else {
        const bool ambiguous = m.reading.status == vision::ReadingStatus::Ambiguous;
        r = refused(ambiguous ? "unambiguous" : "valid_cube",
                    fmt::format("{} ({}); {}", vision::to_string(m.reading.status),
                                m.reading.message, counts));
        r.seen = seen;
      }
    } catch (const std::exception& e) {  // too many facelets unseen, or a view that does not fit
      r = refused("facelets_seen", e.what());
    }
  }
  entry["ok"] = r.ok;
  if (!r.ok) entry["failure"] = {{"check", r.check}, {"detail", r.detail}};
  r.record = entry;
  record_.push_back(entry);
  return r;
}

}  // namespace bimanip::app
