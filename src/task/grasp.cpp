#include "bimanip/task/grasp.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "bimanip/task/cube_orientation.hpp"

namespace bimanip::task {
namespace {

// Two unit axes (u, v) spanning `side`'s face with u x v = outward normal.
std::pair<Eigen::Vector3d, Eigen::Vector3d> face_axes(cube::Face side) {
  const Eigen::Vector3d n = face_normal(side);
  const Eigen::Vector3d u =
      std::abs(n.x()) > 0.5 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
  return {u, n.cross(u)};
}

Eigen::Vector3d jaw_direction(const Grasp& g) {
  const auto [u, v] = face_axes(g.side);
  const double angle = M_PI / 4.0 + g.roll * M_PI / 2.0;
  return std::cos(angle) * u + std::sin(angle) * v;
}

// Cubies (integer coordinates in {-1,0,1}^3) the jaws press on: the two corner columns at the
// ends of the diagonal, through the held layers.
std::vector<Eigen::Vector3i> touched_cubies(const Grasp& g) {
  const Eigen::Vector3d n = face_normal(g.side);
  const Eigen::Vector3d y = jaw_direction(g) * std::sqrt(2.0);
  std::vector<Eigen::Vector3i> out;
  for (double jaw : {1.0, -1.0}) {
    for (int layer = 0; layer < robot::layers_held(g.type); ++layer) {
      const Eigen::Vector3d c = n * (1.0 - layer) + jaw * y;
      out.push_back(c.array().round().cast<int>().matrix());
    }
  }
  return out;
}

}  // namespace

int grasp_index(const Grasp& g) {
  return (static_cast<int>(g.side) * 2 + static_cast<int>(g.type)) * 4 + g.roll;
}

Grasp grasp_from_index(int index) {
  if (index < 0 || index >= kGrasps) throw std::out_of_range("grasp_from_index");
  return Grasp{static_cast<cube::Face>(index / 8), static_cast<robot::GraspType>(index / 4 % 2),
               index % 4};
}

std::string grasp_name(const Grasp& g) {
  return std::string(robot::to_string(g.type)) + "@" + cube::face_letter(g.side) + "/r" +
         std::to_string(g.roll);
}

robot::Grasp robot_grasp(const Grasp& g, const robot::GraspGeometry& geometry) {
  const Eigen::Vector3d y = jaw_direction(g);
  for (const robot::Grasp& r : robot::grasps_from(g.type, g.side, geometry))
    if (r.T_cube_feature.linear().col(1).dot(y) > 0.9) return r;
  throw std::logic_error("robot_grasp: no robot grasp has the jaws of " + grasp_name(g));
}

Eigen::Isometry3d T_cube_tool(const Grasp& g, const robot::GraspGeometry& geometry) {
  return robot_grasp(g, geometry).T_cube_feature;
}

Grasp turned(const Grasp& g, int quarter_turns) {
  Grasp out = g;
  out.roll = ((g.roll - quarter_turns) % 4 + 4) % 4;
  return out;
}

bool jaws_conflict(const Grasp& a, const Grasp& b) {
  if (a.side == b.side) return true;
  if (a.side == opposite(b.side))
    return robot::layers_held(a.type) + robot::layers_held(b.type) > 3;
  for (const auto& ca : touched_cubies(a))
    for (const auto& cb : touched_cubies(b))
      if (ca == cb) return true;
  return false;
}

}  // namespace bimanip::task
