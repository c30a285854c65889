#include "sim/mjcf_compile.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "sim/mujoco_errors.hpp"

namespace bimanip::sim {

ModelPtr compile_mjcf(const std::string& xml, const std::string& what) {
  install_mujoco_handlers();
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* file = "cell.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot allocate the in-memory MJCF file");
  const int i = mj_findFileVFS(vfs.get(), file);
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[i]));
  char error[1000] = "";
  mjModel* m = mj_loadXML(file, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw std::runtime_error("MuJoCo rejected " + what + ": " + error);
  return ModelPtr(m);
}

std::string geom_name(const mjModel* m, int g) {
  if (const char* n = mj_id2name(m, mjOBJ_GEOM, g); n != nullptr && *n != '\0') return n;
  const char* body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
  return fmt::format("{} (geom {})", body != nullptr ? body : "world", g);
}

}  // namespace bimanip::sim
