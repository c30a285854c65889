#pragma once
// What the processes tell each other: plain structs on queues (MRROC++'s MP -> ECP commands,
// ECP -> MP replies, VSP readings). Nothing here runs anything; a distributed mode would
// serialize these same structs.

#include <Eigen/Geometry>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "bimanip/effector/cell_hardware.hpp"
#include "bimanip/skill/automaton.hpp"
#include "bimanip/skill/guard.hpp"
#include "bimanip/skill/parameters.hpp"

namespace bimanip::agents {

using effector::Arm;

// MP -> ECP: run this skill of the library on your arm. Plain data (a name and its typed
// parameters, no code): the ECP builds the automaton, so the same message could travel between
// processes.
struct SkillCommand {
  int id = 0;
  std::string skill;  // the library's name: "reach", "grasp", "turn", "release", "move", ...
  std::string label;  // what it does in the task: "route to f1@R/r2", "turn R", ... (for logs)
  skill::ParameterSet parameters;
  double timeout_s = 60.0;  // the ECP halts the skill after this much sim time
};

// MP -> ECP: stop what you run (its halting path: open the jaws, unload the torque).
struct HaltCommand {
  std::string reason;
};

// ECP -> MP: the skill ended.
struct SkillReport {
  int id = 0;
  Arm arm = Arm::A1;
  std::string skill, label;
  skill::Status status = skill::Status::Idle;
  double t_start_s = 0.0, t_end_s = 0.0;
  std::string guard;    // failure: the innermost guard or invariant that ended it
  std::string failure;  // failure: the whole cause chain in words
  // How often each edge of the skill fired, by its guard's name ("jam_retry": 2): what the task
  // counts (jams detected and recovered).
  std::map<std::string, int> edges_fired;
  std::map<std::string, double> edges_last_s{};  // sim time each edge last fired
};

// What a vision job makes of one image: a pose, facelets, or why not.
struct VisionResult {
  bool ok = false;
  std::string detail;  // "no cube found", "rms 0.4 px", ...
  std::optional<Eigen::Isometry3d> T_world_cube;
  std::string facelets;  // seen facelets, if the job reads colours
  double confidence = 0.0;
};
using VisionJob =
    std::function<VisionResult(const effector::Image& image, const effector::CameraInfo& camera)>;

// MP -> VSP: capture this camera and run this job on the image.
struct SenseCommand {
  int id = 0;
  std::string camera;  // "global", "arm1_eye", ...
  std::string job;     // what the job is, for logs
  VisionJob run;
};

// VSP -> MP.
struct SenseReport {
  int id = 0;
  std::string camera;
  std::string job;
  double t_s = 0.0;
  VisionResult result;
};

}  // namespace bimanip::agents
