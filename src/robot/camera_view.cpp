#include "bimanip/robot/camera_view.hpp"

#include <array>
#include <cmath>

#include "bimanip/robot/arm_kinematics.hpp"

namespace bimanip::robot {

Eigen::Isometry3d camera_looking_at(const Eigen::Vector3d& target, const Eigen::Vector3d& direction,
                                    double distance_m) {
  const Eigen::Vector3d z = -direction.normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  T_world_camera.linear() << x, z.cross(x), z;
  T_world_camera.translation() = target + distance_m * direction.normalized();
  return T_world_camera;
}

Eigen::Vector3d eye_on_approach_axis(const ArmModel& arm) {
  const Eigen::Vector3d cam = (arm.T_flange_tool.inverse() * arm.T_flange_camera).translation();
  return {-cam.x(), -cam.y(), 0.0};
}

std::optional<JointVector> camera_view_joints(const CellModel& cell, effector::Arm arm,
                                              const Eigen::Vector3d& target, double distance_m,
                                              std::span<const Eigen::Vector3d> directions) {
  const auto a = static_cast<std::size_t>(index(arm));
  const ArmModel& model = cell.arms.at(a);
  const ArmKinematics kin(model);
  for (const Eigen::Vector3d& dir : directions)
    for (const double roll : {0.0, M_PI / 2, -M_PI / 2, M_PI}) {  // image x horizontal first
      const Eigen::Isometry3d T_world_tool = camera_looking_at(target, dir, distance_m) *
                                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()) *
                                             model.T_flange_camera.inverse() * model.T_flange_tool;
      if (auto q = kin.inverse_nearest(cell.T_world_base[a].inverse() * T_world_tool,
                                       JointVector::Zero()))
        return q;
    }
  return std::nullopt;
}

std::optional<JointVector> low_cube_view_joints(const CellModel& cell, effector::Arm arm) {
  // Straight from the arm's side, 30 to 40 degrees below: the arm reaches no lower, nor much to
  // the side down there. The post hides the far edge sticker; the other arm's view shows it.
  const double s = arm == effector::Arm::A1 ? 1.0 : -1.0;
  const auto dir = [s](double azimuth_deg, double elevation_deg) {
    const double a = azimuth_deg * M_PI / 180, e = elevation_deg * M_PI / 180;
    return Eigen::Vector3d(-s * std::cos(e) * std::cos(a), -s * std::cos(e) * std::sin(a),
                           std::sin(e));
  };
  const std::array<Eigen::Vector3d, 4> directions{dir(0, -40), dir(20, -40), dir(0, -30),
                                                  dir(20, -30)};
  return camera_view_joints(cell, arm, cell.T_world_cube_home.translation(), 0.25, directions);
}

std::optional<JointVector> default_cube_view_joints(const CellModel& cell, effector::Arm arm) {
  // Seen from arm1's side; arm2, facing it, looks from the opposite side (x and y mirrored), so
  // the two views together show the five faces that are not on the post.
  const double s = arm == effector::Arm::A1 ? 1.0 : -1.0;
  const std::array<Eigen::Vector3d, 3> directions{Eigen::Vector3d(-0.6 * s, -0.5 * s, 0.65),
                                                  Eigen::Vector3d(-0.7 * s, 0.4 * s, 0.6),
                                                  Eigen::Vector3d(-0.8 * s, -0.3 * s, 0.5)};
  return camera_view_joints(cell, arm, cell.T_world_cube_home.translation(), 0.3, directions);
}

}  // namespace bimanip::robot
