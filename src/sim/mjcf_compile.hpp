#pragma once
// MJCF text -> mjModel, through MuJoCo's in-memory file system (the generated cell never touches
// the disk). For the simulated cell and the planning scene.

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace bimanip::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Throws std::runtime_error with MuJoCo's message (prefixed by `what`) if it rejects the XML.
ModelPtr compile_mjcf(const std::string& xml, const std::string& what);

// The geom's name, or its body's and its index when it has none (for messages).
std::string geom_name(const mjModel* m, int g);

}  // namespace bimanip::sim
