// Vision tests run OpenCV on one thread: deterministic and fair on a shared machine.
#include <gtest/gtest.h>

#include <opencv2/core/utility.hpp>

namespace {
class SingleThread : public testing::Environment {
 public:
  void SetUp() override { cv::setNumThreads(1); }
};
const auto* const kEnvironment = testing::AddGlobalTestEnvironment(new SingleThread);
}  // namespace
