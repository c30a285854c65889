#pragma once
// The grasps of the paper (Sec. 4.1): the jaws, shaped like the cube's corner, close along a
// face diagonal on two opposite edges of the cube, coming in along the face's inward normal.
// f1 holds one slice (the layer under that face), f2 holds two slices. Every grasp is the pose
// of its feature frame F_f in the cube frame F_o: T_cube_feature = oT_f of eq. (2); the gripper
// holds it when its tool frame F_e coincides with F_f (z: approach, y: jaw closing).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <string_view>
#include <vector>

#include "bimanip/robot/arm_model.hpp"
#include "bimanip/robot/cube_frames.hpp"

namespace bimanip::robot {

enum class GraspType : std::uint8_t { F1, F2 };  // one slice, two slices

constexpr int layers_held(GraspType type) { return type == GraspType::F1 ? 1 : 2; }
std::string_view to_string(GraspType type);  // "f1", "f2"
// Throws std::invalid_argument naming the text if it is neither "f1" nor "f2".
GraspType parse_grasp_type(std::string_view text);

// What the grasp frames depend on.
struct GraspGeometry {
  double cube_size_m = 0.057;
  double jaw_depth_m = 0.03;
  double clearance_m = 0.002;  // the jaw tips stop this far short of the next layer

  // From the cell: its cube and arm 0's gripper.
  static GraspGeometry from(const CellModel& cell);
};

struct Grasp {
  GraspType type = GraspType::F1;
  Face face = Face::U;  // the jaws come from outside this face
  int diagonal = 0;     // which of the face's two diagonals the jaws close along (0, 1)
  int jaw_side = 0;     // which jaw sits on which edge (0, 1)
  Eigen::Isometry3d T_cube_feature = Eigen::Isometry3d::Identity();
  double jaw_opening_m = 0.0;  // distance between the gripped edges (the face diagonal)

  // "f1 U d0 s1": type, face, diagonal, jaw side.
  [[nodiscard]] std::string name() const;
};

[[nodiscard]] Grasp make_grasp(GraspType type, Face face, int diagonal, int jaw_side,
                               const GraspGeometry& geometry);
// Every grasp the cube allows: 2 types x 6 faces x 2 diagonals x 2 jaw sides = 48.
[[nodiscard]] std::vector<Grasp> all_grasps(const GraspGeometry& geometry);
// The 4 grasps of one type from one face.
[[nodiscard]] std::vector<Grasp> grasps_from(GraspType type, Face face,
                                             const GraspGeometry& geometry);

// The grasp turning the layer of its face by R(n, phi) (the turner's feature after the turn).
[[nodiscard]] Eigen::Isometry3d turned_feature(const Grasp& turner, double phi);

}  // namespace bimanip::robot
