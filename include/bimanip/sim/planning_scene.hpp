#pragma once
// The cell's collision model for motion planning: MuJoCo's own collision detection on the MJCF of
// the cell *as modelled* (config/cell.yaml, no faults: what a controller knows, never the
// simulated world), with every link, gripper and jaw of both arms, the table, the post, the cube
// at the pose the scene is told, and optional boxes. One scratch mjData: not thread-safe.
//
// A state is in collision when two geoms come closer than `padding_m` (MoveIt's padding),
// except pairs of one arm that touch in its zero pose or in nearly every random pose (MoveIt's
// "adjacent" and "always in collision" pairs of the allowed-collision matrix), and the cube on
// its post.

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bimanip/effector/cell_hardware.hpp"
#include "bimanip/robot/arm_model.hpp"
#include "bimanip/sim/obstacle_box.hpp"

namespace bimanip::sim {

struct PlanningSceneOptions {
  double padding_m = 0.005;            // clearance every pair must keep
  double max_extra_padding_m = 0.008;  // what a planner may add to keep farther while planning
  std::vector<ObstacleBox> boxes;
  std::optional<ObstacleBox> table = std::nullopt;  // a support like the post (SimConfig::table)
  double jaw_width_m = 0.056;      // the jaws' opening while moving (narrowed, as the run moves)
  int allowed_pair_samples = 200;  // random poses to find one arm's always-touching pairs
};

// Two geoms too close, by name ("arm1_link3 / table").
struct Collision {
  std::string a, b;
  double distance_m = 0;  // negative: penetrating
};

class PlanningScene {
 public:
  explicit PlanningScene(const robot::CellModel& model, PlanningSceneOptions options = {});
  ~PlanningScene();
  PlanningScene(const PlanningScene&) = delete;
  PlanningScene& operator=(const PlanningScene&) = delete;

  // Where the scene's arms and cube are: the other arm is an obstacle at its set joints.
  void set_joint_positions(effector::Arm arm, const effector::JointVector& q);
  [[nodiscard]] const effector::JointVector& joint_positions(effector::Arm arm) const;
  void set_cube_pose(const Eigen::Isometry3d& T_world_cube);
  // The arm's jaw opening (PlanningSceneOptions::jaw_width_m until set): an arm that has just
  // released stands with its jaws wide open.
  void set_jaw_width(effector::Arm arm, double width_m);
  // The cube held by `holder` (MoveIt's attached object): it moves with that arm's tool at
  // `T_tool_cube`, and the holder's own geoms may touch it (its jaws grip it); the other arm and
  // the table may not, nor its post with `meets_post` (else it may: a carry lifts the cube off it
  // and puts it back on it). A cube left standing meets only the arms.
  void attach_cube(effector::Arm holder, const Eigen::Isometry3d& T_tool_cube,
                   bool meets_post = false);
  void detach_cube();
  // Only the pairs a plan made without them may meet count: the arms' with each other, with the
  // attached cube, and with the obstacle boxes (not the table and the post, which a plan knows).
  void set_arms_only(bool on) { arms_only_ = on; }

  // The first collision of `arm` at `q` (the other arm where it was set), if any; closer than
  // `padding_m` + `extra_m` (extra_m within -padding_m, a penetration, and max_extra_padding_m).
  std::optional<Collision> collision(effector::Arm arm, const effector::JointVector& q,
                                     double extra_m = 0.0);
  bool collision_free(effector::Arm arm, const effector::JointVector& q, double extra_m = 0.0) {
    return !collision(arm, q, extra_m);
  }
  // The arm's points that move farthest (link origins, the jaw centre and the corners of a box
  // around the gripper), in the world.
  std::vector<Eigen::Vector3d> moving_points(effector::Arm arm, const effector::JointVector& q);

  [[nodiscard]] const robot::CellModel& model() const { return model_; }
  [[nodiscard]] double padding_m() const { return options_.padding_m; }
  [[nodiscard]] int allowed_pairs() const;
  [[nodiscard]] long long checks() const { return checks_; }

 private:
  struct Mujoco;
  robot::CellModel model_;
  PlanningSceneOptions options_;
  std::unique_ptr<Mujoco> mj_;
  void set_world_meets_cube(bool on, bool post_too);
  std::array<effector::JointVector, 2> q_{effector::JointVector::Zero(),
                                          effector::JointVector::Zero()};
  struct Attached {
    effector::Arm holder;
    Eigen::Isometry3d T_tool_cube;
  };
  std::optional<Attached> attached_;
  bool arms_only_ = false;
  long long checks_ = 0;
};

}  // namespace bimanip::sim
