#pragma once
// Which grasp, in every layer: its type, the face the jaws come from (along its inward normal)
// and the roll of the jaws about that face's outward normal n. The jaws close along a face
// diagonal, at 45 + 90 * roll degrees from the face's reference axis u (+y on R and L, +x on
// the other faces) towards v = n x u; a clockwise quarter turn of the held layer lowers the roll
// by one. 2 types x 6 faces x 4 rolls = 48 grasps; robot/grasp.hpp gives each its frame.

#include <Eigen/Core>
#include <string>

#include "bimanip/cube/cubie_cube.hpp"
#include "bimanip/robot/grasp_type.hpp"

namespace bimanip::robot {

using cube::Face;

struct GraspId {
  GraspType type = GraspType::F1;
  Face face = Face::U;
  int roll = 0;  // 0..3

  bool operator==(const GraspId&) const = default;
};

inline constexpr int kGrasps = 6 * 2 * 4;
// 0..47, face by face, f1 before f2, then the roll: the planner's tables are laid out by it.
[[nodiscard]] int grasp_index(const GraspId& id);
// Throws std::out_of_range unless 0 <= index < kGrasps.
[[nodiscard]] GraspId grasp_from_index(int index);
[[nodiscard]] std::string grasp_name(const GraspId& id);  // "f1@R/r2": type@face/roll

// The diagonal the jaws close along, scaled to integers: +-u +-v, e.g. (1, 1, 0) for roll 0 on U.
// Its two ends are the columns of cubies the jaws press on.
[[nodiscard]] Eigen::Vector3i jaw_diagonal(const GraspId& id);
// The roll whose jaw_diagonal on `face` is `diagonal`; throws std::invalid_argument if none is.
[[nodiscard]] int roll_along(Face face, const Eigen::Vector3i& diagonal);

}  // namespace bimanip::robot
