#include "bimanip/task/cube_orientation.hpp"

#include <cmath>
#include <stdexcept>

namespace bimanip::task {

const Eigen::Matrix3d& orientation_matrix(int index) {
  return robot::cube_orientations().at(static_cast<std::size_t>(index));
}

int rotated_orientation(int orientation, cube::Face face, int quarter_turns) {
  const Eigen::Matrix3d& R = orientation_matrix(orientation);
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(quarter_turns * M_PI / 2.0, R * face_normal(face)).toRotationMatrix();
  const int index = robot::orientation_index(turn * R, 1e-6);
  if (index < 0) throw std::logic_error("rotated_orientation: left the 24 cube orientations");
  return index;
}

}  // namespace bimanip::task
