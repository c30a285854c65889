// vision/ sub-commands: read-colours (measured RGB -> facelets), read-faces, localize and
// bench vision. Those that need the cube's size take it from the cell file's cube.size.

#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "app/commands.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/vision/camera_config.hpp"
#include "bimanip/vision/colour_resolver.hpp"
#include "bimanip/vision/cube_localizer.hpp"
#include "bimanip/vision/cube_renderer.hpp"
#include "bimanip/vision/face_reader.hpp"
#include "bimanip/vision/sticker_colour_file.hpp"
#include "bimanip/vision/sticker_sampler.hpp"

namespace bimanip::app {
namespace {

// Prints the facelet string, or why there is none (exit 3: ambiguous or impossible reading).
int print_reading(const vision::ColourReading& r) {
  if (r.status != vision::ReadingStatus::Ok) {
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

// `--cell`: the cell file whose cube.size is the cube's edge ($BIMANIP_CELL or config/cell.yaml
// unless given); returns where the path is kept.
std::shared_ptr<std::string> add_cube_size_option(CLI::App* sub) {
  auto path = std::make_shared<std::string>(robot::default_cell_path());
  sub->add_option("--cell", *path,
                  "cell YAML whose cube.size is the cube's edge (default: config/cell.yaml)");
  return path;
}

vision::CubeGeometry cube_of_cell(const std::string& cell_path) {
  return vision::CubeGeometry(robot::load_cell_model(cell_path).cube_size_m);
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
    const std::string name(1, cube::face_letter(f.face));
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
  auto cell = add_cube_size_option(sub);
  on_run(sub, [image, camera, cell] {
    cv::setNumThreads(1);
    const effector::CameraInfo info = vision::load_camera_info(*camera);
    const vision::CubePose pose =
        vision::localize_cube(read_image(*image), info, cube_of_cell(*cell));
    std::cout << pose_json(pose).dump(2) << '\n';
    if (!pose.found) std::cerr << "error: " << pose.failure << '\n';
    return pose.found ? 0 : 3;
  });
}

// Mean CPU and wall milliseconds of `run` over `n` calls.
template <typename F>
std::pair<double, double> time_ms(int n, F run) {
  const std::clock_t c0 = std::clock();
  const auto w0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) run();
  const double cpu = 1e3 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC / n;
  const double wall =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count() / n;
  return {cpu, wall};
}

// A solved cube (the cell's size) seen obliquely by a 640x480 camera, and its sticker colours.
void add_bench(CLI::App& app) {
  auto* sub = bench_command(app)->add_subcommand(
      "vision", "Time colour resolution, Localize and the sticker sampler (one core)");
  auto json = std::make_shared<bool>(false);
  sub->add_flag("--json", *json, "print JSON");
  auto cell = add_cube_size_option(sub);
  on_run(sub, [json, cell] {
    cv::setNumThreads(1);
    vision::CubeScene scene{.geometry = cube_of_cell(*cell)};
    for (int i = 0; i < 54; ++i) scene.facelet_faces[i] = i / 9;
    scene.intrinsics = {640, 480, 600, 600, 319.5, 239.5};
    const Eigen::Vector3d eye = 0.4 * Eigen::Vector3d(0.6, -0.7, 0.8).normalized();
    const Eigen::Vector3d z = -eye.normalized(), x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
    Eigen::Isometry3d T_cube_camera = Eigen::Isometry3d::Identity();
    T_cube_camera.linear() << x, z.cross(x), z;
    T_cube_camera.translation() = eye;
    scene.T_camera_cube = T_cube_camera.inverse();
    effector::CameraInfo camera;
    camera.intrinsics = scene.intrinsics;
    const cv::Mat image = vision::render_cube(scene, vision::RenderOptions::random(7));
    vision::CubeColours colours{};
    for (int i = 0; i < 54; ++i) {
      const double shade = 0.75 + 0.25 * ((i * 7) % 5) / 4.0;
      for (int c = 0; c < 3; ++c)
        colours[i][c] = scene.scheme.rgb[scene.facelet_faces[i]][c] * shade;
    }
    const auto resolve = time_ms(200, [&] { (void)vision::resolve_colours(colours); });
    vision::ResolverOptions flat;  // without the per-face gain
    flat.per_face_gain = false;
    const auto resolve_flat = time_ms(200, [&] { (void)vision::resolve_colours(colours, flat); });
    const vision::CubeGeometry& cube = scene.geometry;
    const auto localize = time_ms(50, [&] { (void)vision::localize_cube(image, camera, cube); });
    const bool found = vision::localize_cube(image, camera, cube).found;
    // The camera frame is the world frame here, so the scene's pose is T_world_cube.
    const auto sample = time_ms(
        200, [&] { (void)vision::sample_stickers(image, camera, cube, scene.T_camera_cube); });
    if (*json) {
      nlohmann::json j{
          {"resolve_colours_cpu_ms", resolve.first},
          {"resolve_colours_wall_ms", resolve.second},
          {"localize_640x480_cpu_ms", localize.first},
          {"localize_640x480_wall_ms", localize.second},
          {"localize_found", found},
          {"sample_stickers_640x480_cpu_ms", sample.first},
          {"sample_stickers_640x480_wall_ms", sample.second},
          {"resolve_colours_flat_cpu_ms", resolve_flat.first},
          {"resolve_colours_flat_wall_ms", resolve_flat.second},
          // One view of the run's identify: localize, sample, resolve.
          {"view_read_640x480_cpu_ms", localize.first + sample.first + resolve.first},
          {"view_read_640x480_wall_ms", localize.second + sample.second + resolve.second}};
      std::cout << j.dump(2) << '\n';
    } else {
      std::cout << "resolve_colours: " << resolve.first << " ms CPU (" << resolve.second
                << " ms wall)\n"
                << "localize 640x480: " << localize.first << " ms CPU (" << localize.second
                << " ms wall)" << (found ? "" : " [cube not found]") << '\n'
                << "sample_stickers 640x480: " << sample.first << " ms CPU (" << sample.second
                << " ms wall)\n"
                << "resolve_colours without the per-face gain: " << resolve_flat.first
                << " ms CPU\n"
                << "one view read (localize + sample + resolve): "
                << localize.first + sample.first + resolve.first << " ms CPU\n";
    }
    return 0;
  });
}

}  // namespace

void add_vision_commands(CLI::App& app) {
  add_bench(app);
  add_read_colours(app);
  add_read_faces(app);
  add_localize(app);
}

}  // namespace bimanip::app
