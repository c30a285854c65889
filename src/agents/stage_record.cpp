#include "bimanip/agents/stage_record.hpp"

#include <fmt/format.h>

namespace bimanip::agents {

std::string stage_line(const StageRecord& r) {
  return fmt::format("[{:8.3f} s] {:<10} {}{}", r.t_end_s, r.name, r.detail,
                     r.physical ? "" : "  (not physical)");
}

}  // namespace bimanip::agents
