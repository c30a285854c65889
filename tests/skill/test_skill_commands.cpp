// End to end: `bimanip skills`.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/cli_runner.hpp"

using bimanip::test::run_cli;

TEST(SkillsCommand, ListsEverySkillWithParametersAndEdges) {
  const auto r = run_cli("skills");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* s : {"localize", "reach", "grasp", "turn", "release"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  EXPECT_NE(r.out.find("torque_nm (real, N m) = 2.5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rotate -> wiggle  jam_retry"), std::string::npos) << r.out;
}

TEST(SkillsCommand, ExportsDotMermaidAndJson) {
  const auto dot = run_cli("skills --dot turn --arm arm2");
  ASSERT_EQ(dot.exit_code, 0) << dot.out;
  EXPECT_EQ(dot.out.rfind("digraph \"arm2.turn\"", 0), 0u) << dot.out;
  const auto mermaid = run_cli("skills --mermaid grasp");
  ASSERT_EQ(mermaid.exit_code, 0) << mermaid.out;
  EXPECT_EQ(mermaid.out.rfind("stateDiagram-v2", 0), 0u);
  const auto json = run_cli("skills --json");
  ASSERT_EQ(json.exit_code, 0);
  const auto j = nlohmann::json::parse(json.out);
  ASSERT_EQ(j.size(), 5u);
  EXPECT_EQ(j[3]["name"], "turn");
  EXPECT_FALSE(j[3]["automaton"]["edges"].empty());
}

TEST(SkillsCommand, UnknownSkillIsAnErrorNamingIt) {
  const auto r = run_cli("skills --dot fly");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(
      r.out.find("error: no skill named 'fly' (known: localize, reach, grasp, turn, release)"),
      std::string::npos)
      << r.out;
}
