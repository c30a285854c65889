// `bimanip skills`: the skill library, its parameters, modes and edges; one skill exported as
// Graphviz DOT or Mermaid, or all of them as JSON. The automata are built with example
// parameters on the test plant (building needs a cell; nothing is run).
#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "bimanip/plant/plant_cell.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/skill/export.hpp"
#include "bimanip/skill/library/skill_definition.hpp"

namespace bimanip::app {

namespace {

struct SkillsOptions {
  std::string dot;
  std::string mermaid;
  bool json = false;
  std::string arm = "arm1";
  std::string cell_path;
};

nlohmann::json parameters_json(const skill::ParameterSchema& schema) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : schema.specs()) {
    nlohmann::json j{{"name", p.name},
                     {"type", skill::to_string(p.type)},
                     {"unit", p.unit},
                     {"description", p.description},
                     {"required", !p.default_value.has_value()}};
    if (p.default_value) j["default"] = skill::format_value(*p.default_value);
    if (std::isfinite(p.min)) j["min"] = p.min;
    if (std::isfinite(p.max)) j["max"] = p.max;
    if (!p.choices.empty()) j["choices"] = p.choices;
    out.push_back(std::move(j));
  }
  return out;
}

void print_listing(const skill::library::SkillDefinition& d, const skill::Automaton& a) {
  std::cout << d.name << " — " << d.description << "\n  parameters:\n";
  const skill::ParameterSchema schema = d.schema();  // keep it alive while iterating
  for (const auto& p : schema.specs()) {
    std::cout << "    " << p.name << " (" << skill::to_string(p.type)
              << (p.unit.empty() ? "" : ", " + p.unit) << ") "
              << (p.default_value ? "= " + skill::format_value(*p.default_value) : "required")
              << ": " << p.description << '\n';
  }
  std::cout << "  modes:";
  for (const auto& m : a.modes())
    std::cout << ' ' << m.name << (m.kind == skill::ModeKind::Normal ? "" : "*");
  std::cout << "\n  edges:\n";
  for (const auto& e : a.edges()) {
    std::cout << "    " << a.modes()[e.from].name << " -> " << a.modes()[e.to].name << "  "
              << e.name << " [" << e.guard.text() << "]\n";
  }
  std::cout << '\n';
}

int run_skills(const SkillsOptions& o) {
  const effector::Arm arm = o.arm == "arm2" ? effector::Arm::A2 : effector::Arm::A1;
  const robot::CellModel cell =
      robot::load_cell_model(o.cell_path.empty() ? robot::default_cell_path() : o.cell_path);
  plant::PlantCell plant(cell);
  skill::library::CellIo io(plant, cell);
  const auto build = [&](const skill::library::SkillDefinition& d) {
    return d.build(io, arm, d.example(cell, arm));
  };
  if (!o.dot.empty()) {
    std::cout << skill::to_dot(*build(skill::library::find_skill(o.dot)));
    return 0;
  }
  if (!o.mermaid.empty()) {
    std::cout << skill::to_mermaid(*build(skill::library::find_skill(o.mermaid)));
    return 0;
  }
  if (o.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& d : skill::library::skill_library()) {
      out.push_back({{"name", d.name},
                     {"description", d.description},
                     {"parameters", parameters_json(d.schema())},
                     {"automaton", skill::to_json(*build(d))}});
    }
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::cout << "Skills (modes marked * are terminal; built for " << o.arm
            << " with example parameters)\n\n";
  for (const auto& d : skill::library::skill_library()) print_listing(d, *build(d));
  return 0;
}

}  // namespace

void add_skill_commands(CLI::App& app) {
  auto opts = std::make_shared<SkillsOptions>();
  CLI::App* sub = app.add_subcommand(
      "skills", "List the manipulation skills (parameters, modes, edges); export one");
  auto* dot = sub->add_option("--dot", opts->dot, "print the skill's automaton as Graphviz DOT");
  auto* mermaid = sub->add_option("--mermaid", opts->mermaid,
                                  "print the skill's automaton as a Mermaid state diagram");
  auto* json = sub->add_flag("--json", opts->json,
                             "print every skill with its parameters and automaton as JSON");
  dot->excludes(mermaid)->excludes(json);
  mermaid->excludes(json);
  sub->add_option("--arm", opts->arm, "arm the skills are built for")
      ->check(CLI::IsMember({"arm1", "arm2"}));
  sub->add_option("--cell", opts->cell_path, "cell description (default: config/cell.yaml)");
  on_run(sub, [opts] { return run_skills(*opts); });
}

}  // namespace bimanip::app
