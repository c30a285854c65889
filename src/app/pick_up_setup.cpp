#include "app/pick_up_setup.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "bimanip/robot/camera_view.hpp"
#include "bimanip/vision/cube_localizer.hpp"
#include "bimanip/vision/image_conversion.hpp"
#include "bimanip/vision/table_cube_finder.hpp"

namespace bimanip::app {
namespace {

agents::VisionResult found_on_table(const effector::Image& image,
                                    const effector::CameraInfo& camera, const vision::TableTop& top,
                                    double cube_size_m) {
  vision::TableFinderOptions o;
  o.cube_size_m = cube_size_m;
  const vision::TableFinding f = vision::find_cube_on_table(vision::to_bgr(image), camera, top, o);
  agents::VisionResult r;
  r.ok = f.found;
  if (!f.found) {
    r.detail = f.failure;
    return r;
  }
  r.T_world_cube = Eigen::Isometry3d(Eigen::Translation3d(f.position));
  r.detail = fmt::format("a blob of {:.0f} px ({:.0f} expected)", f.area_px, f.expected_area_px);
  return r;
}

// The close view's pose: no prior (the global camera gives no rotation), so two faces or more
// must show; once more on the image smoothed where noise broke a face's outlines.
agents::VisionResult refined(const effector::Image& image, const effector::CameraInfo& camera,
                             double cube_size_m) {
  const cv::Mat bgr = vision::to_bgr(image);
  const vision::CubeGeometry geometry(cube_size_m);
  vision::LocalizeOptions o;
  vision::CubePose p = vision::localize_cube(bgr, camera, geometry, o);
  if (!p.found) {
    o.detector.smoothing_px = 1.0;
    if (vision::CubePose q = vision::localize_cube(bgr, camera, geometry, o); q.found)
      p = std::move(q);
  }
  agents::VisionResult r;
  r.ok = p.found;
  r.confidence = p.confidence;
  if (!p.found) {
    r.detail = p.failure;
    return r;
  }
  r.T_world_cube = p.T_world_cube;
  r.detail = fmt::format(
      "{} faces, {} sticker centres, rms {:.2f} px, sigma {:.1f} mm / {:.2f} deg", p.faces.size(),
      p.points, p.rms_px, 1000 * p.position_sigma_m, p.angle_sigma_rad * 180 / M_PI);
  return r;
}

// The nearer arm's eye 0.3 m from the cube (then 0.25 m), from its own side 55 degrees up, then
// to either side of that, lower, steeper: two or three faces in view. Then the other arm's. Each
// in reach (its joints nearest the arm's zero pose), at most four per arm.
std::vector<agents::ViewPoint> close_views(const robot::CellModel& model,
                                           const Eigen::Vector3d& p) {
  std::vector<agents::ViewPoint> views;
  const auto distance = [&](effector::Arm a) {
    return (p - model.T_world_base[index(a)].translation()).head<2>().norm();
  };
  const effector::Arm first = distance(effector::Arm::A1) <= distance(effector::Arm::A2)
                                  ? effector::Arm::A1
                                  : effector::Arm::A2;
  for (const effector::Arm arm : {first, effector::other(first)}) {
    const Eigen::Vector3d towards = (model.T_world_base[index(arm)].translation() - p)
                                        .cwiseProduct(Eigen::Vector3d(1, 1, 0))
                                        .normalized();
    const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(towards);
    const auto dir = [&](double azimuth_deg, double elevation_deg) {
      const double a = azimuth_deg * M_PI / 180, e = elevation_deg * M_PI / 180;
      return Eigen::Vector3d(std::cos(e) * (std::cos(a) * towards + std::sin(a) * side) +
                             std::sin(e) * Eigen::Vector3d::UnitZ());
    };
    int found = 0;
    for (const double distance : {0.3, 0.25})
      for (const Eigen::Vector3d& d : {dir(0, 55), dir(35, 55), dir(-35, 55), dir(0, 40),
                                       dir(35, 72), dir(-35, 72), dir(0, 72)}) {
        if (found == 4) break;
        const auto q = robot::camera_view_joints(model, arm, p, distance, std::span(&d, 1));
        if (!q) continue;
        views.push_back({std::string(effector::name(arm)) + "_eye", arm, *q, {}});
        ++found;
      }
  }
  return views;
}

}  // namespace

agents::PickUpTaskConfig pick_up_config(const robot::CellModel& model,
                                        const sim::ObstacleBox& table,
                                        const agents::PlanExecutionOptions& execution,
                                        double pre_grasp_offset_m) {
  const vision::TableTop top{
      table.T_world_box.translation() + Eigen::Vector3d(0, 0, table.half_extents_m.z()),
      table.half_extents_m.head<2>()};
  const double size = model.cube_size_m;
  agents::PickUpTaskConfig c;
  c.find = [top, size](const effector::Image& image, const effector::CameraInfo& camera) {
    return found_on_table(image, camera, top, size);
  };
  c.refine = [size](const effector::Image& image, const effector::CameraInfo& camera) {
    return refined(image, camera, size);
  };
  c.refine_views = [&model](const Eigen::Vector3d& p) { return close_views(model, p); };
  task::PickUpOptions po;
  po.via.pre_grasp_offset_m = pre_grasp_offset_m;
  c.plan = [&model, po](const Eigen::Isometry3d& T,
                        const std::array<effector::JointVector, 2>& q_now) {
    return task::plan_pick_up(model, T, q_now, po);
  };
  c.execution = execution;
  c.execution.pre_grasp_offset_m = pre_grasp_offset_m;
  c.execution.servo_before_grasp = true;
  return c;
}

}  // namespace bimanip::app
