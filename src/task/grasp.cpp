#include "bimanip/task/grasp.hpp"

#include <vector>

#include "bimanip/task/cube_orientation.hpp"

namespace bimanip::task {
namespace {

// Cubies (integer coordinates in {-1,0,1}^3) the jaws press on: the two corner columns at the
// ends of the diagonal, through the held layers.
std::vector<Eigen::Vector3i> touched_cubies(const GraspId& g) {
  const Eigen::Vector3i n = face_normal(g.face).cast<int>();
  const Eigen::Vector3i y = robot::jaw_diagonal(g);
  std::vector<Eigen::Vector3i> out;
  for (int jaw : {1, -1})
    for (int layer = 0; layer < robot::layers_held(g.type); ++layer)
      out.push_back(n * (1 - layer) + jaw * y);
  return out;
}

}  // namespace

Eigen::Isometry3d T_cube_tool(const GraspId& g, const robot::GraspGeometry& geometry) {
  return robot::make_grasp(g, geometry).T_cube_feature;
}

GraspId turned(const GraspId& g, int quarter_turns) {
  GraspId out = g;
  out.roll = ((g.roll - quarter_turns) % 4 + 4) % 4;
  return out;
}

bool jaws_conflict(const GraspId& a, const GraspId& b) {
  if (a.face == b.face) return true;
  if (a.face == opposite(b.face))
    return robot::layers_held(a.type) + robot::layers_held(b.type) > 3;
  for (const auto& ca : touched_cubies(a))
    for (const auto& cb : touched_cubies(b))
      if (ca == cb) return true;
  return false;
}

}  // namespace bimanip::task
