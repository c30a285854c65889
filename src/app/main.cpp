// bimanip: the command-line entry. Parses the command line, dispatches to one sub-command and
// turns any error into a one-line message on stderr and a non-zero exit code.

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <map>
#include <string>

#include "app/commands.hpp"

namespace bimanip::app {
namespace {
std::map<const CLI::App*, CommandAction>& actions() {
  static std::map<const CLI::App*, CommandAction> registry;
  return registry;
}
}  // namespace

void on_run(CLI::App* sub, CommandAction action) { actions()[sub] = std::move(action); }

CLI::App* bench_command(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == "bench") return sub;
  }
  CLI::App* bench =
      app.add_subcommand("bench", "Measure and print performance figures (JSON with --json)");
  bench->require_subcommand(1);
  return bench;
}

}  // namespace bimanip::app

namespace {

int run(int argc, char** argv) {
  using namespace bimanip::app;
  CLI::App app{"bimanip: skill-based two-arm manipulation (Rubik's cube showcase)"};
  app.set_version_flag("--version", "bimanip 0.1.0");
  app.require_subcommand(1);
  add_cube_commands(app);
  add_solve_commands(app);
  add_run_command(app);
  add_robot_commands(app);
  add_skill_commands(app);
  add_plan_commands(app);
  add_sim_commands(app);
  add_vision_commands(app);
  add_campaign_commands(app);
  add_run_bench_command(app);
  add_planning_commands(app);
  add_view_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 reports a mistyped command only as "A subcommand is required": name it instead.
    if (argc > 1 && argv[1][0] != '-' && app.get_subcommands().empty()) {
      std::string known;
      for (const CLI::App* sub : app.get_subcommands({})) known += " " + sub->get_name();
      std::cerr << "error: unknown command '" << argv[1] << "' (commands:" << known << ")\n";
      return 2;
    }
    return app.exit(e);
  }
  // The action belongs to the deepest chosen sub-command (`bench solver` runs solver's).
  const CLI::App* chosen = &app;
  while (!chosen->get_subcommands().empty()) chosen = chosen->get_subcommands().front();
  const auto it = actions().find(chosen);
  if (it == actions().end()) {
    std::cerr << "error: no action for the chosen command\n";
    return 2;
  }
  return it->second();  // an exception reaches main, which names it
}

}  // namespace

// Nothing escapes main: a command's exception, or one while the commands are set up, is reported
// as "error: <what>" with exit code 1.
int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
  } catch (...) {
    std::cerr << "error: unknown exception\n";
  }
  return 1;
}
