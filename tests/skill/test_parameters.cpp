#include <gtest/gtest.h>

#include "bimanip/skill/parameters.hpp"

using namespace bimanip::skill;

namespace {
ParameterSchema schema() {
  ParameterSchema s("turn");
  s.real("torque_limit_nm", "N m", 2.5, 0.0, 10.0, "jam threshold")
      .integer("max_retries", 2, 0, 5, "wiggle-and-retry attempts")
      .choice("grasp_type", {"single_slice", "double_slice"}, std::nullopt,
              "how the jaws hold the cube")
      .pose("goal", Eigen::Isometry3d::Identity(), "goal pose");
  return s;
}

std::string error_of(const ParameterSet& given) {
  try {
    (void)schema().validate(given);
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Parameters, DefaultsFillAndValuesAreTyped) {
  const auto p = schema().validate(
      ParameterSet().set("grasp_type", std::string("single_slice")).set("torque_limit_nm", 3L));
  EXPECT_EQ(p.real("torque_limit_nm"), 3.0);
  EXPECT_EQ(p.integer("max_retries"), 2);
  EXPECT_EQ(p.choice("grasp_type"), "single_slice");
  EXPECT_THROW((void)p.boolean("grasp_type"), ParameterError);
}

TEST(Parameters, ErrorsNameTheParameter) {
  EXPECT_NE(error_of(ParameterSet()).find("'grasp_type' is required"), std::string::npos);
  ParameterSet base;
  base.set("grasp_type", std::string("single_slice"));
  EXPECT_NE(error_of(ParameterSet(base).set("torque_limit_nm", -1.0))
                .find("'torque_limit_nm' = -1 is below its minimum 0"),
            std::string::npos);
  EXPECT_NE(error_of(ParameterSet(base).set("max_retries", 9L)).find("'max_retries' = 9 is above"),
            std::string::npos);
  EXPECT_NE(error_of(ParameterSet(base).set("torque", 1.0)).find("unknown parameter 'torque'"),
            std::string::npos);
  EXPECT_NE(
      error_of(ParameterSet().set("grasp_type", std::string("fist"))).find("'fist' is not one of"),
      std::string::npos);
  EXPECT_NE(
      error_of(ParameterSet(base).set("max_retries", 1.5)).find("'max_retries' must be a integer"),
      std::string::npos);
  EXPECT_NE(error_of(ParameterSet(base).set("torque_limit_nm", std::nan(""))).find("not finite"),
            std::string::npos);
}
