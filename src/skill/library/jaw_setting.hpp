#pragma once
// A mode that sets the jaws to a width before a motion (Move's "jaws", Reach's "open"): commands
// the width on entry (at the gripper's fast speed: the jaws hold nothing), ends at `next` when
// `set` holds, within 5 s, and halts to `stop`.

#include <string>

#include "bimanip/skill/library/cell_io.hpp"

namespace bimanip::skill::library {

void add_jaw_setting(Automaton& a, CellIo& io, Arm arm, const std::string& mode, double width_m,
                     const std::string& next, const skill::Guard& set, const std::string& stop);

}  // namespace bimanip::skill::library
