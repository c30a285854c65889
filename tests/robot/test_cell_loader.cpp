#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <numbers>
#include <regex>

#include "robot_test_support.hpp"

namespace bimanip::robot {
namespace {

std::string repo_yaml() {
  std::ifstream in(std::string(BIMANIP_SOURCE_DIR) + "/config/cell.yaml");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The message of the error raised by parsing `text`, or "" when it parses.
std::string error_of(const std::string& text) {
  try {
    (void)parse_cell_model(text, "cell.yaml");
  } catch (const CellConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CellLoader, RepoCellHasTwoFacingIrp6Arms) {
  const CellModel& c = test::repo_cell();
  ASSERT_EQ(c.arms[0].joints.size(), 6u);
  ASSERT_EQ(c.arms[1].joints.size(), 6u);
  EXPECT_EQ(c.arms[0].name, "arm1");
  EXPECT_EQ(c.arms[1].name, "arm2");
  EXPECT_NEAR((c.T_world_base[0].translation() - c.T_world_base[1].translation()).norm(), 2.1,
              1e-12);
  // Facing each other: each base's x axis points at the other base.
  const Eigen::Vector3d d = c.T_world_base[1].translation() - c.T_world_base[0].translation();
  EXPECT_GT(c.T_world_base[0].linear().col(0).dot(d.normalized()), 0.999);
  EXPECT_LT(c.T_world_base[1].linear().col(0).dot(d.normalized()), -0.999);
  // Degrees in the file become radians.
  EXPECT_NEAR(c.arms[1].joints[0].upper_rad, 170.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_NEAR(c.arms[0].joints[3].T_parent_joint.translation().x(), 0.67, 1e-15);
  EXPECT_NEAR(c.arms[0].T_flange_tool.translation().z(), 0.25, 1e-15);
  EXPECT_DOUBLE_EQ(c.arms[0].gripper.min_width_m, 0.053);
  EXPECT_DOUBLE_EQ(c.arms[0].gripper.max_width_m, 0.11);
  EXPECT_DOUBLE_EQ(c.cube_size_m, 0.057);
  EXPECT_EQ(c.arms[0].links.size(), 6u);
}

TEST(CellLoader, WrongTypeNamesTheKeyPath) {
  // Give arm2 its own copy of the joints (the file shares arm1's) and break one value.
  YAML::Node root = YAML::Load(repo_yaml());
  YAML::Node joints = YAML::Clone(root["arms"][1]["joints"]);
  joints[2]["limits"]["upper"] = "high";
  root["arms"][1].remove("joints");
  root["arms"][1]["joints"] = joints;
  YAML::Emitter out;
  out << root;
  const std::string message = error_of(out.c_str());
  EXPECT_NE(
      message.find("cell.yaml: arms[1].joints[2].limits.upper: expected a number, got 'high'"),
      std::string::npos)
      << message;
}

TEST(CellLoader, MissingKeyIsNamed) {
  const std::string text =
      std::regex_replace(repo_yaml(), std::regex("      jaw_depth: 0.03\n"), "");
  EXPECT_NE(error_of(text).find("arms[0].gripper.jaw_depth: missing"), std::string::npos)
      << error_of(text);
}

TEST(CellLoader, BadUnitsAndShapesAreNamed) {
  const std::string deg = repo_yaml();
  EXPECT_NE(error_of(std::regex_replace(deg, std::regex("angle: deg"), "angle: grad"))
                .find("units.angle: expected 'rad' or 'deg'"),
            std::string::npos);
  EXPECT_NE(
      error_of(std::regex_replace(deg, std::regex("length: m"), "length: mm")).find("units.length"),
      std::string::npos);
  EXPECT_NE(error_of(std::regex_replace(deg, std::regex("size: 0.057"), "size: [1, 2]"))
                .find("cube.size: expected a number"),
            std::string::npos);
  EXPECT_NE(error_of(std::regex_replace(deg, std::regex("axis: \\[0, 0, 1\\]"), "axis: [0, 1]"))
                .find("arms[0].joints[0].axis: expected a list of 3 numbers"),
            std::string::npos);
  EXPECT_NE(error_of(std::regex_replace(deg, std::regex("lower: -40, upper: 40"),
                                        "lower: 40, upper: -40"))
                .find("arms[0].joints[1].limits.upper: must be greater"),
            std::string::npos);
  EXPECT_NE(error_of("arms: [").find("not valid YAML"), std::string::npos);
  EXPECT_NE(error_of("- 1\n- 2\n").find("expected a mapping"), std::string::npos);
}

TEST(CellLoader, RadiansAreTheDefault) {
  // Without `units`, 3.0 means 3 rad.
  std::string text =
      std::regex_replace(repo_yaml(), std::regex("units: \\{length: m, angle: deg\\}"), "");
  text = std::regex_replace(text, std::regex("lower: -170, upper: 170"), "lower: -3.0, upper: 3.0");
  const CellModel c = parse_cell_model(text);
  EXPECT_DOUBLE_EQ(c.arms[0].joints[0].upper_rad, 3.0);
}

TEST(CellLoader, MissingFileIsAnError) {
  EXPECT_THROW((void)load_cell_model("/nonexistent/cell.yaml"), CellConfigError);
}

}  // namespace
}  // namespace bimanip::robot
