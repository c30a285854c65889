#pragma once
// The names and units of the signals CellIo declares in its SignalSpace, the ones the skills'
// guards read: one list, used by cell_io.cpp to declare them and by whoever looks a signal up by
// name. docs/interfaces.md describes each (unit, frame, meaning) in a table that must name exactly
// these; tests/skill/library/test_signal_names.cpp checks the table, this list and what CellIo
// declares against each other.

#include <array>
#include <string>
#include <string_view>

#include "bimanip/effector/cell_hardware.hpp"

namespace bimanip::skills::signal_names {

// A signal of one arm: its full name is "<arm>/<suffix>" with <arm> = effector::name(arm)
// ("arm1", "arm2"), e.g. "arm1/wrist/force". Unit "" for poses, booleans and ratios.
struct ArmSignalName {
  std::string_view suffix;
  std::string_view unit;
};

inline constexpr ArmSignalName kToolPose{"tool/pose", ""};
inline constexpr ArmSignalName kWristForce{"wrist/force", "N"};
inline constexpr ArmSignalName kWristTorque{"wrist/torque", "N m"};
inline constexpr ArmSignalName kWristForceNorm{"wrist/force_norm", "N"};
inline constexpr ArmSignalName kWristAppliedTz{"wrist/applied_tz", "N m"};
inline constexpr ArmSignalName kJoint6Position{"joint6/position", "rad"};
inline constexpr ArmSignalName kGripperWidth{"gripper/width", "m"};
inline constexpr ArmSignalName kGripperNormalForce{"gripper/normal_force", "N"};
inline constexpr ArmSignalName kGripperSlipRatio{"gripper/slip_ratio", ""};
inline constexpr ArmSignalName kJaw0Contact{"gripper/jaw0/contact", ""};
inline constexpr ArmSignalName kJaw1Contact{"gripper/jaw1/contact", ""};
inline constexpr ArmSignalName kBothContacts{"gripper/both_contacts", ""};
inline constexpr ArmSignalName kAnyContact{"gripper/any_contact", ""};
inline constexpr ArmSignalName kMotionDone{"motion/done", ""};

// Every per-arm signal, in declaration order.
inline constexpr std::array kArmSignals{
    kToolPose,       kWristForce,   kWristTorque,        kWristForceNorm,   kWristAppliedTz,
    kJoint6Position, kGripperWidth, kGripperNormalForce, kGripperSlipRatio, kJaw0Contact,
    kJaw1Contact,    kBothContacts, kAnyContact,         kMotionDone,
};

// The one signal of the cell, not of an arm: T_world_cube, written by Localize.
inline constexpr std::string_view kCubePose = "cube/pose";

// "arm1/wrist/force" for (A1, kWristForce).
inline std::string full_name(effector::Arm arm, const ArmSignalName& signal) {
  std::string s(effector::name(arm));
  s += '/';
  s += signal.suffix;
  return s;
}

}  // namespace bimanip::skills::signal_names
