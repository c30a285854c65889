#include "bimanip/sim/two_hand_turn.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "bimanip/common/clock.hpp"
#include "bimanip/robot/grasp.hpp"

namespace bimanip::sim {
namespace {

using effector::Arm;

// The reachable grasp of `type` from `face` (robot/grasp.hpp: jaws across a face diagonal, in
// the grooves) whose joint 6 has the most room for a quarter turn.
robot::JointVector solve(const robot::CellModel& model, Arm arm,
                         const Eigen::Isometry3d& T_world_cube, robot::GraspType type,
                         robot::Face face) {
  const robot::ArmKinematics kin(model.arms[index(arm)]);
  const robot::JointModel& j6 = model.arms[index(arm)].joints[5];
  std::optional<robot::JointVector> best;
  double best_room = -1e9;
  robot::IkFailure failure{};
  for (const robot::Grasp& g : robot::grasps_from(type, face, robot::GraspGeometry(model))) {
    const Eigen::Isometry3d T = T_world_cube * g.T_cube_feature;
    const auto q = kin.inverse_nearest(model.T_world_base[index(arm)].inverse() * T,
                                       robot::JointVector::Zero(), &failure);
    if (!q) continue;
    const double room = std::max(j6.upper_rad - (*q)[5], (*q)[5] - j6.lower_rad);
    if (room > best_room) {
      best = q;
      best_room = room;
    }
  }
  if (!best)
    throw std::runtime_error(std::string(effector::name(arm)) +
                             " cannot reach its grasp: " + failure.message);
  return *best;
}

// Internal wrench at each wrist: the reading minus the empty gripper's weight at the current
// pose minus what it was when the phase began (the grasp's own squeeze, the cube's weight).
effector::Wrench compensated(const SimCell& cell, Arm a) {
  effector::Wrench w = cell.read(a).wrist;
  const effector::Wrench g = cell.gripper_gravity_wrench(a);
  w.force -= g.force;
  w.torque -= g.torque;
  return w;
}

class StatsAccumulator {
 public:
  void rest(const SimCell& cell) {
    for (Arm a : effector::kArms) rest_[index(a)] = compensated(cell, a);
  }
  void add(const SimCell& cell) {
    for (Arm a : effector::kArms) {
      const effector::Wrench w = compensated(cell, a);
      const double f = (w.force - rest_[index(a)].force).norm();
      const double t = (w.torque - rest_[index(a)].torque).norm();
      stats_.peak_force_per_arm_n[index(a)] = std::max(stats_.peak_force_per_arm_n[index(a)], f);
      stats_.peak_force_n = std::max(stats_.peak_force_n, f);
      stats_.peak_torque_nm = std::max(stats_.peak_torque_nm, t);
      sum_sq_ += f * f;
      ++n_;
    }
  }
  [[nodiscard]] TurnPhaseStats result() const {
    TurnPhaseStats s = stats_;
    s.rms_force_n = n_ > 0 ? std::sqrt(sum_sq_ / n_) : 0.0;
    return s;
  }

 private:
  std::array<effector::Wrench, 2> rest_;
  TurnPhaseStats stats_;
  double sum_sq_ = 0.0;
  int n_ = 0;
};

}  // namespace

TwoHandGrasp plan_r_turn_grasp(const robot::CellModel& model,
                               const Eigen::Isometry3d& T_world_cube) {
  TwoHandGrasp g;
  g.q_holder = solve(model, Arm::A1, T_world_cube, robot::GraspType::F2, robot::Face::L);
  g.q_turner = solve(model, Arm::A2, T_world_cube, robot::GraspType::F1, robot::Face::R);
  const robot::JointModel& j6 = model.arms[1].joints[5];
  g.turn_direction = g.q_turner[5] + M_PI / 2 <= j6.upper_rad ? 1 : -1;
  if (g.q_turner[5] - M_PI / 2 < j6.lower_rad && g.turn_direction < 0) {
    throw std::runtime_error("arm2's joint 6 has no quarter turn of room at the grasp");
  }
  return g;
}

PositionTurnResult position_controlled_turn(SimCell& cell, const TwoHandGrasp& grasp,
                                            double turn_time_s) {
  PositionTurnResult result;
  const cube::CubieCube before = cell.cube_truth().state;
  const int quarters_before = cell.cube_truth().completed_quarter_turns;
  cell.set_joint_positions(Arm::A1, grasp.q_holder);
  cell.set_joint_positions(Arm::A2, grasp.q_turner);
  effector::ArmCommand holder, turner;
  holder.position = grasp.q_holder;
  turner.position = grasp.q_turner;
  cell.write(Arm::A1, holder);
  cell.write(Arm::A2, turner);
  auto run = [&](double seconds, StatsAccumulator* acc) {
    const int n = static_cast<int>(std::lround(seconds / cell.servo_period_s()));
    for (int i = 0; i < n; ++i) {
      cell.step();
      if (acc != nullptr) acc->add(cell);
    }
  };
  run(0.1, nullptr);
  StatsAccumulator grasping;
  grasping.rest(cell);
  holder.gripper_width_m = turner.gripper_width_m = 0.04;  // squeeze at the force limit
  holder.gripper_max_force_n = turner.gripper_max_force_n = 40.0;
  cell.write(Arm::A1, holder);
  cell.write(Arm::A2, turner);
  run(0.3, &grasping);
  result.grasp = grasping.result();

  StatsAccumulator turning;
  turning.rest(cell);  // internal force of the turn itself, on top of the grasp
  const int n = static_cast<int>(std::lround(turn_time_s / cell.servo_period_s()));
  const double rate = grasp.turn_direction * (M_PI / 2) / turn_time_s;
  const double t0 = common::thread_cpu_s();
  for (int i = 1; i <= n + 100; ++i) {
    const double s = std::min(1.0, static_cast<double>(i) / n);
    turner.position[5] = grasp.q_turner[5] + s * grasp.turn_direction * M_PI / 2;
    turner.velocity[5] = i <= n ? rate : 0.0;
    cell.write(Arm::A2, turner);
    cell.step();
    turning.add(cell);
    ++result.turn_steps;
    if (i == n / 2) {
      const auto counts = cell.contacts_and_constraints();
      result.contacts = counts[0];
      result.constraint_rows = counts[1];
    }
  }
  result.turn_cpu_s = common::thread_cpu_s() - t0;
  result.turn = turning.result();

  holder.gripper_width_m = turner.gripper_width_m = 0.091;
  cell.write(Arm::A1, holder);
  cell.write(Arm::A2, turner);
  run(0.2, nullptr);
  cube::CubieCube expected = before;
  cube::apply_face_turn(expected, cube::Face::R, grasp.turn_direction > 0 ? 1 : 3);
  const CubeTruth t = cell.cube_truth();
  result.completed = t.state == expected && t.completed_quarter_turns == quarters_before + 1;
  return result;
}

}  // namespace bimanip::sim
