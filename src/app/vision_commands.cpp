// vision/ sub-commands: read-colours (measured RGB -> facelets).

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "app/commands.hpp"
#include "bimanip/vision/camera_config.hpp"
#include "bimanip/vision/colour_resolver.hpp"
#include "bimanip/vision/cube_localizer.hpp"
#include "bimanip/vision/face_reader.hpp"
#include "bimanip/vision/sticker_colour_file.hpp"

namespace bimanip::app {
namespace {

// Prints the facelet string, or why there is none (exit 3: ambiguous or impossible reading).
int print_reading(const vision::ColourReading& r) {
  if (r.status != vision::ReadingStatus::kOk) {
    std::cerr << "error: " << vision::to_string(r.status) << " reading: " << r.message << '\n';
    return 3;
  }
  std::cout << r.facelets << '\n';
  return 0;
}

void add_read_colours(CLI::App& app) {
  auto* sub = app.add_subcommand("read-colours",
                                 "Resolve 54 measured sticker colours (JSON) to a facelet string");
  auto file = std::make_shared<std::string>();
  sub->add_option("FILE", *file,
                  "JSON {\"1\": [R, G, B], ...}: squares 1..54, faces U, L, F, R, B, D")
      ->required();
  on_run(sub, [file] {
    return print_reading(vision::resolve_colours(vision::load_sticker_colours(*file)));
  });
}

cv::Mat read_image(const std::string& path) {
  cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  if (img.empty()) throw std::runtime_error("cannot read image " + path);
  return img;
}

void add_read_faces(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "read-faces",
      "Read a cube from six photos, one face each (U R F D L B), held as in the usual net");
  auto files = std::make_shared<std::vector<std::string>>();
  auto debug = std::make_shared<std::string>();
  sub->add_option("PHOTOS", *files, "U.png R.png F.png D.png L.png B.png")->required()->expected(6);
  sub->add_option("--debug", *debug,
                  "directory to write each photo with the detected sticker grid drawn");
  on_run(sub, [files, debug] {
    cv::setNumThreads(1);
    std::array<cv::Mat, 6> photos;
    for (int f = 0; f < 6; ++f) photos[f] = read_image((*files)[f]);
    const vision::CubeFromFaces r = vision::read_cube_faces(photos);
    if (!debug->empty()) {
      std::filesystem::create_directories(*debug);
      for (int f = 0; f < 6; ++f)
        cv::imwrite(*debug + "/" + "URFDLB"[f] + "-grid.png",
                    vision::draw_face_grids(photos[f], {r.grids[f]}));
    }
    return print_reading(r.reading);
  });
}

nlohmann::json pose_json(const vision::CubePose& p) {
  nlohmann::json j;
  j["found"] = p.found;
  if (!p.found) {
    j["failure"] = p.failure;
    return j;
  }
  const Eigen::Vector3d t = p.T_world_cube.translation();
  const Eigen::Quaterniond q(p.T_world_cube.linear());
  j["frame"] = "T_world_cube (cube frame: origin at the centre, x to R, y to B, z to U)";
  j["position"] = {t.x(), t.y(), t.z()};
  j["quaternion_wxyz"] = {q.w(), q.x(), q.y(), q.z()};
  j["confidence"] = p.confidence;
  j["reprojection_rms_px"] = p.rms_px;
  j["stickers_used"] = p.points;
  j["faces_seen"] = nlohmann::json::array();
  j["facelets_seen"] = nlohmann::json::object();
  for (const auto& f : p.faces) {
    const std::string name(1, "URFDLB"[f.face]);
    j["faces_seen"].push_back(name);
    j["facelets_seen"][name] = f.facelets;
  }
  return j;
}

void add_localize(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "localize", "Find the cube in one image and print its pose in the world (JSON)");
  auto image = std::make_shared<std::string>();
  auto camera = std::make_shared<std::string>();
  sub->add_option("IMAGE", *image, "colour image (PNG, JPEG, ...)")->required();
  sub->add_option("--camera", *camera,
                  "camera YAML: intrinsics (width height fx fy cx cy), T_world_camera")
      ->required();
  on_run(sub, [image, camera] {
    cv::setNumThreads(1);
    const effector::CameraInfo info = vision::load_camera_info(*camera);
    const vision::CubePose pose = vision::localize_cube(read_image(*image), info);
    std::cout << pose_json(pose).dump(2) << '\n';
    if (!pose.found) std::cerr << "error: " << pose.failure << '\n';
    return pose.found ? 0 : 3;
  });
}

}  // namespace

void add_vision_commands(CLI::App& app) {
  add_read_colours(app);
  add_read_faces(app);
  add_localize(app);
}

}  // namespace bimanip::app
