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
// The structure alone, compact enough for every skill start in a run's log: the modes (name,
// kind, nested regions) and the edges (from, to, name, guard predicate).
nlohmann::json to_outline_json(const Automaton& a);
// Modes with their flows, invariants and regions; edges with guards and resets.
std::string describe(const Automaton& a);

}  // namespace bimanip::skill
