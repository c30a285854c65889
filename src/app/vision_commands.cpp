// vision/ sub-commands: read-colours (measured RGB -> facelets).

#include <filesystem>
#include <iostream>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "app/commands.hpp"
#include "bimanip/vision/colour_resolver.hpp"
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

}  // namespace

void add_vision_commands(CLI::App& app) {
  add_read_colours(app);
  add_read_faces(app);
}

}  // namespace bimanip::app
