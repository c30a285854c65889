#pragma once
// Scenarios on the test plant, one per skill edge to exercise; shared by the skill tests and the
// edge-coverage test (which runs them all and checks that every declared edge fired).
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "bimanip/plant/plant_cell.hpp"
#include "bimanip/skill/compose.hpp"
#include "bimanip/skill/library/skill_definition.hpp"

namespace bimanip::skill::library::testing {

struct ScenarioResult {
  skill::Status status = skill::Status::Idle;
  std::string failure;             // FailureCause::to_string of the root
  std::string failure_what;        // root cause's guard or invariant name
  std::set<std::string> fired;     // "automaton:from->to"
  std::set<std::string> declared;  // every edge of every automaton in the task
  double end_time = 0.0;
  int quarter_turns = 0;
  double face_angle = 0.0;
  bool arm1_holding = false, arm2_holding = false;
  Eigen::Vector3d cube_position = Eigen::Vector3d::Zero();
  Eigen::Isometry3d arm1_tool = Eigen::Isometry3d::Identity(),
                    arm2_tool = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d located = Eigen::Isometry3d::Identity();
  // CellIo's sighted offsets of arm1 at the end (the relative one zero when none).
  Eigen::Vector3d arm1_frame_offset = Eigen::Vector3d::Zero(),
                  arm1_relative_offset = Eigen::Vector3d::Zero();
  std::string placed_in_frame_of;  // CellIo::placed_in_frame_of at the end: "arm1", "arm2", "none"
  double peak_internal_force_n = 0.0;  // largest |f1 - f2| / 2 (world) the controllers measured
  double highest_cube_z_m = 0.0;
  std::string summary;
};

using Scenario = std::function<ScenarioResult()>;
// name -> scenario
std::vector<std::pair<std::string, Scenario>> all_scenarios();
ScenarioResult run_scenario(const std::string& name);

}  // namespace bimanip::skill::library::testing
