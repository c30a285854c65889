#pragma once
// A joint path as a flow and its guards, shared by the skills that move through via-points
// (Move, Reach's route, Release's way out): one trajectory through the points, blended past each
// (control::JointPathTrajectory: no stop at a via-point), that arrives when it is done and the
// measured tool pose is at the last point's.

#include <string>

#include "bimanip/skill/library/cell_io.hpp"
#include "bimanip/skill/parameters.hpp"

namespace bimanip::skill::library {

struct ArrivalTolerance {
  double position_m = 0.002;
  double angle_rad = 0.02;
};

class JointPath {
 public:
  // `point` is the internal signal of the via-point the arm is heading for (declared by the
  // skill, one per arm and skill, e.g. "arm1/move/point").
  // `exact_last`: the last segment followed on its line (control::JointPathOptions).
  JointPath(CellIo& io, Arm arm, skill::ConfigPath path, skill::Signal<double> point,
            bool exact_last = false);

  // The flow: command the whole path on entry, then follow which point it is heading for.
  [[nodiscard]] skill::Flow flow() const;
  // Arrived: the last point's motion is done and the measured tool pose is within `tol` of it.
  [[nodiscard]] skill::Guard arrived(const std::string& name, ArrivalTolerance tol) const;
  // The motion to the last point is under way (or done).
  [[nodiscard]] skill::Guard on_last_segment(const std::string& name) const;
  [[nodiscard]] bool empty() const { return path_.empty(); }

 private:
  CellIo* io_;
  Arm arm_;
  skill::ConfigPath path_;
  skill::Signal<double> point_;
  bool exact_last_;
  Eigen::Isometry3d T_world_goal_;  // the tool at the last point, by the model's kinematics
};

}  // namespace bimanip::skill::library
