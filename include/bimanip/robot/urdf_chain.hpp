#pragma once
// A URDF's joint chain from a base link to a tip link, as an ArmModel the generic solvers (and
// the closed form, when the geometry allows) work on. Revolute and continuous joints become
// JointModels; fixed joints fold into the next joint's origin, and those after the last moving
// joint into T_flange_tool (so the tool frame is the tip link). Each moving joint's child link
// gives the LinkInertia (mass, origin of <inertial>, diagonal of <inertia>).

#include <stdexcept>
#include <string>

#include "bimanip/robot/arm_model.hpp"

namespace bimanip::robot {

class UrdfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads the file at `path`. Errors name the file, the joint or link and the attribute at fault.
[[nodiscard]] ArmModel load_urdf_chain(const std::string& path, const std::string& base_link,
                                       const std::string& tip_link);
[[nodiscard]] ArmModel parse_urdf_chain(const std::string& xml, const std::string& base_link,
                                        const std::string& tip_link,
                                        const std::string& source = "<urdf>");

}  // namespace bimanip::robot
