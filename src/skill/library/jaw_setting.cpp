#include "jaw_setting.hpp"

#include <fmt/format.h>

#include "bimanip/skill/library/skill_definition.hpp"

namespace bimanip::skill::library {

void add_jaw_setting(Automaton& a, CellIo& io, Arm arm, const std::string& mode, double width_m,
                     const std::string& next, const skill::Guard& set, const std::string& stop) {
  CellIo* iop = &io;
  a.flow(mode,
         {fmt::format("gripper width -> {:g} m, fast", width_m), {}, [=](skill::FlowContext& c) {
            if (c.entered) iop->controller(arm).gripper().open(width_m, true);
          }});
  a.edge(mode, next, set);
  a.invariant(mode, within_time("in_time", 5.0));
  a.halt_path(mode, stop);
}

}  // namespace bimanip::skill::library
