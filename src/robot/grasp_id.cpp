#include "bimanip/robot/grasp_id.hpp"

#include <array>
#include <stdexcept>
#include <utility>

#include "bimanip/robot/cube_frames.hpp"

namespace bimanip::robot {
namespace {

// The face's reference axis u and v = n x u (u, v, n right-handed).
std::pair<Eigen::Vector3i, Eigen::Vector3i> roll_axes(Face face) {
  const Eigen::Vector3i n = face_normal(face).cast<int>();
  const Eigen::Vector3i u = n.x() != 0 ? Eigen::Vector3i::UnitY() : Eigen::Vector3i::UnitX();
  return {u, n.cross(u)};
}

// The signs of the jaw diagonal along (u, v) at 45, 135, 225 and 315 degrees.
constexpr std::array<std::array<int, 2>, 4> kRollSigns{{{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}};

}  // namespace

int grasp_index(const GraspId& id) {
  return (static_cast<int>(id.face) * 2 + static_cast<int>(id.type)) * 4 + id.roll;
}

GraspId grasp_from_index(int index) {
  if (index < 0 || index >= kGrasps) throw std::out_of_range("grasp_from_index");
  return {.type = static_cast<GraspType>(index / 4 % 2),
          .face = static_cast<Face>(index / 8),
          .roll = index % 4};
}

std::string grasp_name(const GraspId& id) {
  return std::string(to_string(id.type)) + "@" + cube::face_letter(id.face) + "/r" +
         std::to_string(id.roll);
}

Eigen::Vector3i jaw_diagonal(const GraspId& id) {
  const auto [u, v] = roll_axes(id.face);
  const auto [a, b] = kRollSigns.at(static_cast<std::size_t>(id.roll));
  return a * u + b * v;
}

int roll_along(Face face, const Eigen::Vector3i& diagonal) {
  for (int roll = 0; roll < 4; ++roll)
    if (jaw_diagonal({.face = face, .roll = roll}) == diagonal) return roll;
  throw std::invalid_argument(std::string("roll_along: not a diagonal of face ") +
                              cube::face_letter(face));
}

}  // namespace bimanip::robot
