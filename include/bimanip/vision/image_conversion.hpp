#pragma once
// Between the effector contract's Image (8-bit RGB rows) and OpenCV's BGR matrices.

#include <opencv2/core.hpp>

#include "bimanip/effector/cell_hardware.hpp"

namespace bimanip::vision {

// Copies an RGB Image into a CV_8UC3 BGR matrix; throws if the buffer size does not match.
cv::Mat to_bgr(const effector::Image& image);
effector::Image to_image(const cv::Mat& bgr);

}  // namespace bimanip::vision
