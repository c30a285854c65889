#pragma once
// The VSP's colour reading in `bimanip run`: each camera's image is localized and kept as a view
// (the cube's pose as that camera sees it, so each arm's calibration errors stay in its own view);
// read() samples every kept view's stickers at its pose and resolves the 54 together
// (vision::read_posed_views), the face on the post from the cube's constraints alone. An ambiguous
// or impossible reading is refused by name, never guessed.

#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bimanip/agents/cube_task.hpp"
#include "bimanip/vision/cube_geometry.hpp"
#include "bimanip/vision/posed_views_reader.hpp"

namespace bimanip::app {

class CubeViewReader {
 public:
  // The file a recording already wrote for this camera's last image (`bimanip run`'s images/).
  using RecordedImage = std::function<std::string(const std::string& camera)>;
  // Every image is written to dir/view-N.ppm (what the VSP saw), unless `recorded` names it.
  CubeViewReader(vision::CubeGeometry cube, std::filesystem::path dir, RecordedImage recorded = {});

  // The job of one camera's image: the cube localized (after the first view, near where that
  // camera, or else the first, saw it before; `any_orientation` when the plan may have turned it
  // whole), kept for read(); the localizer's pose and the facelets it named.
  agents::VisionResult add(const effector::Image& image, const effector::CameraInfo& camera,
                           bool any_orientation);
  // Resolves every view of this stage ("identify", "look"): those added since the last read of
  // another stage. A stage read again (more views taken) reads its first views too.
  agents::CubeReading read(const std::string& stage);

  // Every reading so far, for the summary: its views, and each facelet seen or inferred.
  [[nodiscard]] const nlohmann::json& record() const { return record_; }

  // Facelets a reading may take from the cube's constraints alone: the face on the post.
  static constexpr int kMaxUnseen = 9;

 private:
  vision::CubeGeometry cube_;
  std::filesystem::path dir_;
  RecordedImage recorded_;
  int images_ = 0;
  std::vector<vision::PosedView> views_;
  std::string stage_;     // of the last read
  std::size_t mark_ = 0;  // views_ up to the last read
  std::optional<Eigen::Isometry3d> first_;
  std::map<std::string, Eigen::Isometry3d> seen_by_;  // camera -> where it last saw the cube
  nlohmann::json record_ = nlohmann::json::array();
  nlohmann::json pending_ = nlohmann::json::array();  // the kept views' records
};

}  // namespace bimanip::app
