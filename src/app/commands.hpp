#pragma once
// Sub-command registration: one function per layer, each adding its commands to the app.
// Every command's action (CommandAction) returns its exit code and throws on errors, so that main()
// owns exit codes and error printing (`error: <message>`, exit 1).

#include <CLI/CLI.hpp>
#include <functional>

namespace bimanip::app {

// The action run when a sub-command is chosen; returns the process exit code.
using CommandAction = std::function<int()>;

// Registers `sub` with its action; main() runs the action of the sub-command the user picked.
void on_run(CLI::App* sub, CommandAction action);

}  // namespace bimanip::app

namespace bimanip::app {
// The shared `bench` parent command: each layer adds its benchmark as a sub-command of it
// (`bimanip bench solver`, `bimanip bench kinematics`, ...). Created on first use.
CLI::App* bench_command(CLI::App& app);

// One registration function per layer; main() calls each (add yours there too).
void add_cube_commands(CLI::App& app);
void add_solve_commands(CLI::App& app);
void add_run_command(CLI::App& app);
void add_skill_commands(CLI::App& app);
void add_robot_commands(CLI::App& app);
void add_plan_commands(CLI::App& app);
void add_sim_commands(CLI::App& app);
void add_vision_commands(CLI::App& app);
void add_campaign_commands(CLI::App& app);
void add_run_bench_command(CLI::App& app);
void add_planning_commands(CLI::App& app);
void add_view_command(CLI::App& app);
}  // namespace bimanip::app
