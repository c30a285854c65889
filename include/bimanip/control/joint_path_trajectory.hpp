#pragma once
// A joint-space path through via-points, followed without stopping at them: straight segments
// joined by circular blends, each blend passing within `max_deviation_rad` of its via-point
// (the path of Kunz and Stilman's time-optimal trajectory generation, as in MoveIt), timed by a
// forward-backward pass over the path's length under every joint's velocity and acceleration
// limits (on a blend, half of each joint's acceleration goes to the turn, half to speeding up or
// slowing down). Starts and ends at rest, and rests at a corner it does not blend (straight back,
// or into an exact last segment). A single segment is the synchronized straight line of
// JointTrajectory.

#include <vector>

#include "bimanip/control/joint_trajectory.hpp"

namespace bimanip::control {

struct JointPathOptions {
  // How far a blend may pass from its via-point. 0.01 made each via-point of a route nearly a stop
  // (a 30-degree corner taken at about 0.3 rad/s); 0.05 saved 9.5 s of seed 1's 304 s, 0.1 another
  // 3.7 s a run over seeds 1..20 (issue 17; the transit check samples the blended path as it is
  // followed). A blend takes at most half of each segment beside it.
  double max_deviation_rad = 0.1;
  // No blend into the last segment: it is followed on its line (a carry's descent onto its
  // placement; cutting into it brought the cube down on the post's edge, off its pin).
  bool exact_last_segment = false;
  double step_rad = 0.001;  // the timing grid along the path
};

class JointPathTrajectory {
 public:
  JointPathTrajectory() = default;
  // `points` from the start; consecutive duplicates are dropped. Throws std::invalid_argument
  // for no point, a point that is not finite, or a limit that is not positive (naming the joint).
  JointPathTrajectory(const std::vector<JointVector>& points, const JointVector& max_velocity,
                      const JointVector& max_acceleration, JointPathOptions options = {});

  [[nodiscard]] double duration() const { return t_.empty() ? 0.0 : t_.back(); }
  [[nodiscard]] JointSample sample(double t) const;
  [[nodiscard]] const JointVector& goal() const { return goal_; }
  // The via-point (an index into the points given, 0 the start) the arm is heading for at t:
  // one past each via-point once the path is past its blend's middle.
  [[nodiscard]] int heading_for(double t) const;
  [[nodiscard]] double length() const { return s_.empty() ? 0.0 : s_.back(); }

 private:
  struct Piece {  // a line (radius 0) or a circular arc, from path length s0 for `length`
    double s0 = 0.0, length = 0.0, radius = 0.0;
    // The line's start and direction; the arc's unit vector from its centre to its start, its
    // direction at its start, and its centre.
    JointVector start = JointVector::Zero(), direction = JointVector::Zero();
    JointVector tangent = JointVector::Zero(), centre = JointVector::Zero();
  };
  struct Progress {
    double s, v, a;
  };
  [[nodiscard]] Progress progress(double t) const;
  void add_pieces(const std::vector<JointVector>& p, double max_deviation, bool exact_last);
  void time_path(const JointVector& vmax, const JointVector& amax, double step);
  [[nodiscard]] const Piece& piece_at(double s) const;
  struct Bounds {
    double speed, accel;
  };
  [[nodiscard]] Bounds bounds(double s0, double s1, const JointVector& vmax,
                              const JointVector& amax) const;
  [[nodiscard]] static JointSample at_piece(const Piece& q, double s, double v, double a);
  [[nodiscard]] JointSample at(double s, double v, double a) const;  // pose and its derivatives

  std::vector<Piece> pieces_;
  std::vector<double> s_, v_, t_;  // the timing grid: path length, speed, time
  std::vector<double> passed_s_;   // where each via-point counts as passed, by index
  std::vector<double> rest_s_;     // where the path comes to rest: its corners without an arc
  std::vector<int> point_index_;   // of each kept point, its index in the points given
  JointVector goal_ = JointVector::Zero();
};

// The path an arm follows from `start` through `via` under `limits`: the one the controller runs
// (ArmController::move_joint_path), the transit check samples and the time estimate times.
[[nodiscard]] JointPathTrajectory joint_path_from(const JointVector& start,
                                                  const std::vector<JointVector>& via,
                                                  const JointLimits& limits,
                                                  JointPathOptions options = {});

}  // namespace bimanip::control
