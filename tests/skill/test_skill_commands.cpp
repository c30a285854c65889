// End to end: `bimanip skills`.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "app/cli_runner.hpp"

using bimanip::test::run_cli;

namespace {

// Every mode and edge of the JSON `automaton` is in `text`, as `mode(name)` and
// `edge(from, to, name)` write them.
template <typename Mode, typename Edge>
void expect_drawn(const nlohmann::json& automaton, const std::string& text, Mode mode, Edge edge) {
  ASSERT_FALSE(automaton["modes"].empty());
  ASSERT_FALSE(automaton["edges"].empty());
  for (const auto& m : automaton["modes"]) {
    const std::string drawn = mode(m["name"].get<std::string>());
    EXPECT_NE(text.find(drawn), std::string::npos) << drawn;
  }
  for (const auto& e : automaton["edges"]) {
    const std::string drawn = edge(e["from"].get<std::string>(), e["to"].get<std::string>(),
                                   e["guard"]["name"].get<std::string>());
    EXPECT_NE(text.find(drawn), std::string::npos) << drawn;
  }
}

}  // namespace

TEST(SkillsCommand, ListsEverySkillWithParametersAndEdges) {
  const auto r = run_cli("skills");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  // Each skill's listing starts on a line of its own, "<name> — <description>", in order.
  std::size_t at = 0;
  for (const char* s : {"localize", "reach", "grasp", "turn", "release"}) {
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
    const std::size_t heading = r.out.find(std::string("\n").append(s).append(" — "), at);
    EXPECT_NE(heading, std::string::npos) << s << "\n" << r.out;
    at = heading == std::string::npos ? at : heading;
  }
  EXPECT_NE(r.out.find("torque_nm (real, N m) = 1.8: torque set-point"), std::string::npos) << r.out;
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
  ASSERT_EQ(j.size(), 7u);  // localize, reach, grasp, turn, release, move, lift
  EXPECT_EQ(j[3]["name"], "turn");
  EXPECT_FALSE(j[3]["automaton"]["edges"].empty());
  // The exports draw the automata the JSON lists, every mode and edge named; the DOT one is
  // built for arm2, so its guards read arm2's signals.
  using S = const std::string&;
  expect_drawn(
      j[3]["automaton"], dot.out, [](S m) { return "\n  " + m + " [label=\"" + m; },
      [](S from, S to, S edge) {
        return "\n  " + from + " -> " + to + " [label=\"" + edge + "\n";
      });
  EXPECT_NE(dot.out.find("arm2/"), std::string::npos);
  EXPECT_EQ(dot.out.find("arm1/"), std::string::npos);
  ASSERT_EQ(j[2]["name"], "grasp");
  expect_drawn(
      j[2]["automaton"], mermaid.out, [](S m) { return "state \"" + m + "\" as " + m; },
      [](S from, S to, S edge) { return "\n  " + from + " --> " + to + " : " + edge + " ["; });
}

TEST(SkillsCommand, UnknownSkillIsAnErrorNamingIt) {
  const auto r = run_cli("skills --dot fly");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find(
                "error: no skill named 'fly' (known: localize, reach, grasp, turn, release, move, lift)"),
            std::string::npos)
      << r.out;
}
