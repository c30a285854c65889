// The signal names are one list: signal_names.hpp, what CellIo declares, and the table of
// docs/interfaces.md name the same signals with the same units (and the table the same types).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bimanip/plant/plant_cell.hpp"
#include "bimanip/robot/cell_loader.hpp"
#include "bimanip/skill/library/cell_io.hpp"
#include "bimanip/skill/library/signal_names.hpp"

using namespace bimanip;
using effector::Arm;
namespace names = bimanip::skills::signal_names;

namespace {

struct Row {
  std::string type;
  std::string unit;  // "" where the table says "—"
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line.substr(1));  // after the leading '|'
  std::string cell;
  while (std::getline(in, cell, '|')) out.push_back(trim(cell));
  return out;
}

// The signal table of docs/interfaces.md (the table under "## Signals"): name -> type, unit.
std::map<std::string, Row> documented_signals() {
  const std::string path = std::string(BIMANIP_SOURCE_DIR) + "/docs/interfaces.md";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::map<std::string, Row> rows;
  std::string line;
  bool in_section = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) in_section = line.rfind("## Signals", 0) == 0;
    if (!in_section || line.rfind("| `", 0) != 0) continue;
    const auto c = cells(line);
    if (c.size() < 5) throw std::runtime_error("short signal row: " + line);
    std::string name = c[0];
    std::erase(name, '`');
    if (!rows.emplace(name, Row{c[1], c[2] == "—" ? "" : c[2]}).second)
      throw std::runtime_error("signal documented twice: " + name);
  }
  return rows;
}

// The names as the table writes them: per-arm signals under "<arm>/".
std::map<std::string, std::string> listed_signals() {
  std::map<std::string, std::string> out;  // name -> unit
  for (const auto& s : names::kArmSignals) out["<arm>/" + std::string(s.suffix)] = s.unit;
  out[std::string(names::kCubePose)] = "";
  return out;
}

}  // namespace

TEST(SignalNames, TheDocsTableNamesExactlyTheListedSignalsWithTheirUnits) {
  const auto documented = documented_signals();
  const auto listed = listed_signals();
  for (const auto& [name, unit] : listed) {
    const auto it = documented.find(name);
    if (it == documented.end()) {
      ADD_FAILURE() << name << " is not in docs/interfaces.md's signal table";
      continue;
    }
    EXPECT_EQ(it->second.unit, unit) << name;
  }
  for (const auto& [name, row] : documented)
    EXPECT_TRUE(listed.contains(name)) << name << " is documented but not in signal_names.hpp";
}

TEST(SignalNames, CellIoDeclaresExactlyTheListedSignalsAsDocumented) {
  const robot::CellModel cell = robot::load_cell_model(robot::default_cell_path());
  plant::PlantCell plant(cell);
  const skills::CellIo io(plant, cell);
  const auto documented = documented_signals();

  std::map<std::string, std::string> expected;  // full name -> table name
  for (Arm arm : effector::kArms)
    for (const auto& s : names::kArmSignals)
      expected[names::full_name(arm, s)] = "<arm>/" + std::string(s.suffix);
  expected[std::string(names::kCubePose)] = std::string(names::kCubePose);

  std::size_t declared = 0;
  for (const auto& info : io.space()->signals()) {
    ++declared;
    const auto it = expected.find(info.name);
    if (it == expected.end()) {
      ADD_FAILURE() << "CellIo declares " << info.name << ", which signal_names.hpp does not list";
      continue;
    }
    const auto row = documented.find(it->second);
    if (row == documented.end()) {
      ADD_FAILURE() << it->second << " is not in docs/interfaces.md's signal table";
      continue;
    }
    EXPECT_EQ(info.unit, row->second.unit) << info.name;
    EXPECT_EQ(std::string(skill::to_string(info.type)), row->second.type) << info.name;
  }
  EXPECT_EQ(declared, expected.size());
  EXPECT_EQ(io.signals(Arm::A1).force.name(), "arm1/wrist/force");
  EXPECT_EQ(io.signals(Arm::A2).force_norm.name(), "arm2/wrist/force_norm");
  EXPECT_EQ(io.cube_pose().name(), "cube/pose");
}
