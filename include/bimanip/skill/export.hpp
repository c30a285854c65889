#pragma once
// Looking at an automaton: Graphviz DOT, Mermaid state diagram, JSON, and a readable summary.
// Nested automata (regions) are drawn inside the mode that runs them.

#include <nlohmann/json.hpp>
#include <string>

#include "bimanip/skill/automaton.hpp"

namespace bimanip::skill {

std::string to_dot(const Automaton& a);
std::string to_mermaid(const Automaton& a);
nlohmann::json to_json(const Automaton& a);
// Modes with their flows, invariants and regions; edges with guards and resets.
std::string describe(const Automaton& a);

}  // namespace bimanip::skill
