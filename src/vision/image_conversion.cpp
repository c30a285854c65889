#include "bimanip/vision/image_conversion.hpp"

#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace bimanip::vision {

cv::Mat to_bgr(const effector::Image& image) {
  const auto expected =
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3;
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != expected)
    throw std::invalid_argument("image: " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " does not match its " +
                                std::to_string(image.rgb.size()) + " bytes");
  const cv::Mat rgb(image.height, image.width, CV_8UC3,
                    const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

effector::Image to_image(const cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3)
    throw std::invalid_argument("to_image: expected an 8-bit 3-channel matrix");
  effector::Image image;
  image.width = bgr.cols;
  image.height = bgr.rows;
  image.rgb.resize(static_cast<std::size_t>(bgr.cols) * static_cast<std::size_t>(bgr.rows) * 3);
  cv::Mat rgb(bgr.rows, bgr.cols, CV_8UC3, image.rgb.data());
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return image;
}

}  // namespace bimanip::vision
