#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>

#include "bimanip/robot/urdf_chain.hpp"
#include "robot_test_support.hpp"

namespace bimanip::robot {
namespace {

// The IRp-6 arm of config/cell.yaml written as a URDF by hand, with a fixed mounting joint
// before joint1 and the tool as a fixed joint after joint6.
constexpr const char* kIrp6Urdf = R"(<?xml version="1.0"?>
<robot name="irp6">
  <link name="world"/>
  <link name="base"/>
  <link name="l1"><inertial><mass value="40"/><origin xyz="0 0 0.5"/><inertia ixx="4" iyy="4" izz="0.4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="l2"/><link name="l3"/><link name="l4"/><link name="l5"/><link name="l6"/>
  <link name="tool"/>
  <joint name="mount" type="fixed"><parent link="world"/><child link="base"/></joint>
  <joint name="joint1" type="revolute"><parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="1.5707963267948966" effort="300"/></joint>
  <joint name="joint2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.95" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-0.6981317007977318" upper="0.6981317007977318" velocity="1" effort="400"/></joint>
  <joint name="joint3" type="revolute"><parent link="l2"/><child link="l3"/>
    <origin xyz="0 0 0.455"/><axis xyz="0 1 0"/><limit lower="-1.0471975511965976" upper="1.4835298641951802" velocity="1" effort="250"/></joint>
  <joint name="joint4" type="revolute"><parent link="l3"/><child link="l4"/>
    <origin xyz="0.67 0 0"/><axis xyz="0 1 0"/><limit lower="-1.5707963267948966" upper="1.6057029118347832" velocity="2" effort="60"/></joint>
  <joint name="joint5" type="revolute"><parent link="l4"/><child link="l5"/>
    <axis xyz="0 0 1"/><limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="2" effort="40"/></joint>
  <joint name="joint6" type="revolute"><parent link="l5"/><child link="l6"/>
    <origin xyz="0.19 0 0" rpy="0 1.5707963267948966 0"/><axis xyz="0 0 1"/><limit lower="-2.8797932657906435" upper="2.930407814427822" velocity="3" effort="20"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="l6"/><child link="tool"/><origin xyz="0 0 0.25"/></joint>
</robot>
)";

TEST(UrdfChain, EqualsTheYamlChain) {
  const ArmModel urdf = parse_urdf_chain(kIrp6Urdf, "world", "tool", "irp6.urdf");
  const ArmModel& yaml = test::repo_cell().arms[0];
  ASSERT_EQ(urdf.joints.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(urdf.joints[i].name, yaml.joints[i].name);
    EXPECT_TRUE(urdf.joints[i].T_parent_joint.isApprox(yaml.joints[i].T_parent_joint, 1e-12)) << i;
    EXPECT_TRUE(urdf.joints[i].axis.isApprox(yaml.joints[i].axis, 1e-12)) << i;
    EXPECT_NEAR(urdf.joints[i].lower_rad, yaml.joints[i].lower_rad, 1e-3) << i;
    EXPECT_NEAR(urdf.joints[i].upper_rad, yaml.joints[i].upper_rad, 1e-3) << i;
  }
  EXPECT_TRUE(urdf.T_flange_tool.isApprox(yaml.T_flange_tool, 1e-12));
  EXPECT_DOUBLE_EQ(urdf.links[0].mass_kg, 40.0);
  EXPECT_DOUBLE_EQ(urdf.links[0].com.z(), 0.5);
  // Same forward kinematics, and the closed form applies to the URDF chain too.
  const ArmKinematics a(urdf), b(yaml);
  EXPECT_TRUE(a.has_closed_form()) << a.closed_form_unavailable_reason();
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    const JointVector q = test::random_within_limits(yaml, rng);
    EXPECT_TRUE(a.T_base_tool(q).isApprox(b.T_base_tool(q), 1e-12));
  }
}

TEST(UrdfChain, GenericSolverWorksOnAChainWithoutAClosedForm) {
  // Move joint5 4 cm along the forearm: the wrist axes no longer meet, so only the numerical solver
  // applies.
  const std::string offset = std::regex_replace(kIrp6Urdf, std::regex("<child link=\"l5\"/>"),
                                                "<child link=\"l5\"/><origin xyz=\"0.04 0 0\"/>");
  const ArmKinematics k(parse_urdf_chain(offset, "base", "tool"));
  EXPECT_FALSE(k.has_closed_form());
  EXPECT_NE(k.closed_form_unavailable_reason().find("spherical wrist"), std::string::npos);
  std::mt19937_64 rng(9);
  int solved = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const JointVector q = test::random_within_limits(k.model(), rng);
    const auto all = k.inverse_all(k.T_base_tool(q));
    if (all.empty()) continue;
    ++solved;
    EXPECT_LT(pose_error(k.T_base_tool(all.front()), k.T_base_tool(q)).position_m, 1e-9);
    EXPECT_TRUE(k.within_limits(all.front()));
  }
  EXPECT_GE(solved, 27);
}

TEST(UrdfChain, CellYamlCanTakeAnArmFromAUrdf) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("bimanip_urdf_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "irp6.urdf") << kIrp6Urdf;
  std::ifstream in(std::string(BIMANIP_SOURCE_DIR) + "/config/cell.yaml");
  std::string yaml{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  yaml = std::regex_replace(yaml, std::regex("joints: \\*irp6_joints"),
                            "urdf: {file: irp6.urdf, base_link: world, tip_link: tool}");
  std::ofstream(dir / "cell.yaml") << yaml;
  const CellModel cell = load_cell_model((dir / "cell.yaml").string());
  const ArmKinematics from_urdf(cell.arms[1]), from_yaml(cell.arms[0]);
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = test::random_within_limits(cell.arms[0], rng);
    EXPECT_TRUE(from_urdf.T_base_tool(q).isApprox(from_yaml.T_base_tool(q), 1e-12));
  }
  // A wrong tip link is reported under the arm's key.
  std::ofstream(dir / "bad.yaml") << std::regex_replace(yaml, std::regex("tip_link: tool"),
                                                        "tip_link: hand");
  try {
    (void)load_cell_model((dir / "bad.yaml").string());
    ADD_FAILURE() << "accepted a missing link";
  } catch (const CellConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("arms[1].urdf: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no link named 'hand'"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(UrdfChain, ErrorsNameTheJointAndAttribute) {
  const auto error_of = [](const std::string& xml, const std::string& base = "world",
                           const std::string& tip = "tool") {
    try {
      (void)parse_urdf_chain(xml, base, tip, "irp6.urdf");
    } catch (const UrdfError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string bad_origin =
      std::regex_replace(kIrp6Urdf, std::regex("xyz=\"0.67 0 0\""), "xyz=\"0.67 0\"");
  EXPECT_NE(error_of(bad_origin)
                .find("irp6.urdf: joint 'joint4' <origin>: xyz=\"0.67 0\": expected 3 numbers"),
            std::string::npos)
      << error_of(bad_origin);
  const std::string bad_limit =
      std::regex_replace(kIrp6Urdf, std::regex("upper=\"1.4835298641951802\""), "upper=\"high\"");
  EXPECT_NE(error_of(bad_limit).find("joint 'joint3' <limit>: upper=\"high\": expected a number"),
            std::string::npos)
      << error_of(bad_limit);
  const std::string prismatic =
      std::regex_replace(kIrp6Urdf, std::regex("name=\"joint2\" type=\"revolute\""),
                         "name=\"joint2\" type=\"prismatic\"");
  EXPECT_NE(error_of(prismatic).find("joint 'joint2': type 'prismatic'"), std::string::npos);
  EXPECT_NE(error_of(kIrp6Urdf, "tool", "world").find("is not below link 'tool'"),
            std::string::npos);
  EXPECT_NE(error_of(kIrp6Urdf, "world", "hand").find("no link named 'hand'"), std::string::npos);
  EXPECT_NE(error_of("<robot").find("not valid XML"), std::string::npos);
  EXPECT_THROW((void)load_urdf_chain("/nonexistent.urdf", "a", "b"), UrdfError);
}

}  // namespace
}  // namespace bimanip::robot
