#include "bimanip/robot/grasp.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bimanip::robot {
namespace {

// The two in-face axes of a face, in a fixed cyclic order (x->y, y->z, z->x).
void face_axes(Face face, Eigen::Vector3d& e1, Eigen::Vector3d& e2) {
  const Eigen::Vector3d n = face_normal(face).cwiseAbs();
  const int k = n.x() > 0.5 ? 0 : (n.y() > 0.5 ? 1 : 2);
  e1 = Eigen::Vector3d::Unit((k + 1) % 3);
  e2 = Eigen::Vector3d::Unit((k + 2) % 3);
}

}  // namespace

std::string_view to_string(GraspType type) { return type == GraspType::F1 ? "f1" : "f2"; }

GraspType parse_grasp_type(std::string_view text) {
  if (text == "f1") return GraspType::F1;
  if (text == "f2") return GraspType::F2;
  throw std::invalid_argument("grasp type '" + std::string(text) + "' is neither f1 nor f2");
}

GraspGeometry GraspGeometry::from(const CellModel& cell) {
  GraspGeometry g;
  g.cube_size_m = cell.cube_size_m;
  g.jaw_depth_m = cell.arms[0].gripper.jaw_depth_m;
  return g;
}

std::string Grasp::name() const {
  return std::string(type == GraspType::F1 ? "f1 " : "f2 ") + cube::face_letter(face) + " d" +
         std::to_string(diagonal) + " s" + std::to_string(jaw_side);
}

Grasp make_grasp(GraspType type, Face face, int diagonal, int jaw_side,
                 const GraspGeometry& geometry) {
  const double s = geometry.cube_size_m;
  const double layer = s / 3.0;
  const double slices = type == GraspType::F1 ? 1.0 : 2.0;
  // How deep the jaw tips go past the face: the held slices, less the clearance, at most the
  // jaws' depth.
  const double insertion = std::min(geometry.jaw_depth_m, slices * layer - geometry.clearance_m);
  const Eigen::Vector3d n = face_normal(face);
  Eigen::Vector3d e1, e2;
  face_axes(face, e1, e2);
  const Eigen::Vector3d diag =
      (e1 + (diagonal == 0 ? 1.0 : -1.0) * e2) / std::sqrt(2.0) * (jaw_side == 0 ? 1.0 : -1.0);
  Grasp g{type, face, diagonal, jaw_side, Eigen::Isometry3d::Identity(), s * std::sqrt(2.0)};
  const Eigen::Vector3d z = -n;  // approach: into the cube
  const Eigen::Vector3d y = diag;
  g.T_cube_feature.linear() << y.cross(z), y, z;
  // Jaw centre half a jaw depth back from the tips.
  g.T_cube_feature.translation() = n * (0.5 * s - insertion + 0.5 * geometry.jaw_depth_m);
  return g;
}

std::vector<Grasp> grasps_from(GraspType type, Face face, const GraspGeometry& geometry) {
  std::vector<Grasp> out;
  for (int d = 0; d < 2; ++d)
    for (int side = 0; side < 2; ++side) out.push_back(make_grasp(type, face, d, side, geometry));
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
  R.linear() = rotation(face_normal(turner.face), phi);
  return R * turner.T_cube_feature;
}

}  // namespace bimanip::robot
