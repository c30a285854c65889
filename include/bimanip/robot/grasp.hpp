#pragma once
// The grasps of the paper (Sec. 4.1): the jaws, shaped like the cube's corner, close along a
// face diagonal on two opposite edges of the cube, coming in along the face's inward normal.
// f1 holds one slice (the layer under that face), f2 holds two slices. Every grasp is the pose
// of its feature frame F_f in the cube frame F_o: T_cube_feature = oT_f of eq. (2); the gripper
// holds it when its tool frame F_e coincides with F_f (z: approach, y: jaw closing).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "bimanip/robot/arm_model.hpp"
#include "bimanip/robot/cube_frames.hpp"
#include "bimanip/robot/grasp_id.hpp"
#include "bimanip/robot/grasp_type.hpp"

namespace bimanip::robot {

// What the grasp frames depend on, taken from the cell: its cube and arm 0's gripper.
// The jaw tips stop this far short of the next layer. Jaws touching it clamp the two layers
// together and the cube locks them (a turn stalls, or a turning layer snaps back into its lock:
// 16-20 N m spikes at 2 mm on seed 11, 7 N m at 5 mm); 5 mm covers a grasp's millimetres.
inline constexpr double kLayerClearanceM = 0.005;

struct GraspGeometry {
  explicit GraspGeometry(const CellModel& cell);

  double cube_size_m;
  double jaw_depth_m;
  double clearance_m = kLayerClearanceM;
};

struct Grasp {
  GraspId id;
  Eigen::Isometry3d T_cube_feature = Eigen::Isometry3d::Identity();
  double jaw_opening_m = 0.0;  // distance between the gripped edges (the face diagonal)
};

[[nodiscard]] Grasp make_grasp(const GraspId& id, const GraspGeometry& geometry);
// Every grasp the cube allows (kGrasps): f1 then f2, faces in kAllFaces order, each face's four
// as grasps_from lists them.
[[nodiscard]] std::vector<Grasp> all_grasps(const GraspGeometry& geometry);
// The 4 grasps of one type from one face: the jaws along the face's first diagonal (e1 + e2 of
// its axes in cyclic order x, y, z), both ways round, then along the second (e1 - e2). Callers
// that take the first that fits rely on this order.
[[nodiscard]] std::vector<Grasp> grasps_from(GraspType type, Face face,
                                             const GraspGeometry& geometry);

// The grasp turning the layer of its face by R(n, phi) (the turner's feature after the turn).
[[nodiscard]] Eigen::Isometry3d turned_feature(const Grasp& turner, double phi);

}  // namespace bimanip::robot
