#pragma once
// A camera's calibration as YAML:
//
//   name: global                      # optional
//   intrinsics: {width: 640, height: 480, fx: 600, fy: 600, cx: 319.5, cy: 239.5}
//   T_world_camera:                   # the camera frame (x right, y down, z forward) in the world
//     translation: [0.4, -0.3, 0.5]   # metres
//     quaternion: [w, x, y, z]        # unit quaternion, normalised on reading
//
// Errors name the key that is missing or wrong.

#include <string>
#include <string_view>

#include "bimanip/effector/cell_hardware.hpp"

namespace bimanip::vision {

effector::CameraInfo parse_camera_info(std::string_view yaml_text,
                                       const std::string& source = "camera");
effector::CameraInfo load_camera_info(const std::string& path);

}  // namespace bimanip::vision
