#include "bimanip/robot/grasp.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bimanip::robot {
namespace {

// The two in-face axes of a face, in a fixed cyclic order (x->y, y->z, z->x).
void face_axes(Face face, Eigen::Vector3i& e1, Eigen::Vector3i& e2) {
  const Eigen::Vector3d n = face_normal(face).cwiseAbs();
  const int k = n.x() > 0.5 ? 0 : (n.y() > 0.5 ? 1 : 2);
  e1 = Eigen::Vector3i::Unit((k + 1) % 3);
  e2 = Eigen::Vector3i::Unit((k + 2) % 3);
}

}  // namespace

GraspGeometry::GraspGeometry(const CellModel& cell)
    : cube_size_m(cell.cube_size_m), jaw_depth_m(cell.arms[0].gripper.jaw_depth_m) {}

Grasp make_grasp(const GraspId& id, const GraspGeometry& geometry) {
  const double s = geometry.cube_size_m;
  const double layer = s / 3.0;
  const double slices = id.type == GraspType::F1 ? 1.0 : 2.0;
  // How deep the jaw tips go past the face: the held slices, less the clearance, at most the
  // jaws' depth.
  const double insertion = std::min(geometry.jaw_depth_m, slices * layer - geometry.clearance_m);
  const Eigen::Vector3d n = face_normal(id.face);
  Eigen::Vector3i e1, e2;
  face_axes(id.face, e1, e2);
  // The jaw diagonal is side * (e1 + across * e2), normalised in this order so that its zero
  // component carries side's sign (signed zeros show in printed poses and in atan2).
  const Eigen::Vector3i d = jaw_diagonal(id);
  const double side = d.dot(e1);
  const double across = d.dot(e2) * side;
  const Eigen::Vector3d diag =
      (e1.cast<double>() + across * e2.cast<double>()) / std::sqrt(2.0) * side;
  Grasp g{id, Eigen::Isometry3d::Identity(), s * std::sqrt(2.0)};
  const Eigen::Vector3d z = -n;  // approach: into the cube
  const Eigen::Vector3d y = diag;
  g.T_cube_feature.linear() << y.cross(z), y, z;
  // Jaw centre half a jaw depth back from the tips.
  g.T_cube_feature.translation() = n * (0.5 * s - insertion + 0.5 * geometry.jaw_depth_m);
  return g;
}

std::vector<Grasp> grasps_from(GraspType type, Face face, const GraspGeometry& geometry) {
  Eigen::Vector3i e1, e2;
  face_axes(face, e1, e2);
  std::vector<Grasp> out;
  for (int across : {1, -1})
    for (int side : {1, -1}) {
      const int roll = roll_along(face, side * (e1 + across * e2));
      out.push_back(make_grasp({.type = type, .face = face, .roll = roll}, geometry));
    }
  return out;
}

std::vector<Grasp> all_grasps(const GraspGeometry& geometry) {
  std::vector<Grasp> out;
  for (GraspType t : {GraspType::F1, GraspType::F2})
    for (Face f : kAllFaces) {
      auto g = grasps_from(t, f, geometry);
      out.insert(out.end(), g.begin(), g.end());
    }
  return out;
}

Eigen::Isometry3d turned_feature(const Grasp& turner, double phi) {
  Eigen::Isometry3d R = Eigen::Isometry3d::Identity();
  R.linear() = rotation(face_normal(turner.id.face), phi);
  return R * turner.T_cube_feature;
}

}  // namespace bimanip::robot
