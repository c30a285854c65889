#pragma once
// A joint path as a flow and its guards, shared by the skills that move through via-points
// (Move, Reach's route, Release's way out): the arm goes to each point in turn (one synchronized
// trapezoidal motion each) and arrives when the last motion is done and the measured tool pose
// is at the last point's.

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
  // `point` is the internal signal that counts the points commanded so far (declared by the
  // skill, one per arm and skill, e.g. "arm1/move/point").
  JointPath(CellIo& io, Arm arm, skill::ConfigPath path, skill::Signal<double> point);

  // The flow: command point 0 on entry, the next one each time a motion ends.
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
  Eigen::Isometry3d T_world_goal_;  // the tool at the last point, by the model's kinematics
};

}  // namespace bimanip::skill::library
