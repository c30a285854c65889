#pragma once
// Composition of skills into tasks. Each combinator builds an ordinary Automaton whose modes run
// the parts as nested regions, so a composed task is inspected, checked, traced and exported
// exactly like a single skill (nesting: any skill can be a mode of a larger automaton).

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bimanip/skill/automaton.hpp"

namespace bimanip::skill {

using AutomatonPtr = std::shared_ptr<const Automaton>;

// Runs the steps one after the other; the first failure fails the whole, with its cause inside.
std::shared_ptr<Automaton> sequence(const std::string& name,
                                    const std::vector<AutomatonPtr>& steps);

// Two arms in phases with a barrier after each: both arms must finish phase k before either
// starts phase k+1 (as when both must hold the cube before the turn). A null entry means that
// arm idles in that phase. If one arm fails, the other is halted (its halting path runs) and
// the whole fails with the failed arm's cause.
std::shared_ptr<Automaton> parallel_phases(
    const std::string& name, const std::vector<std::pair<AutomatonPtr, AutomatonPtr>>& phases);

// Recovery: on failure of `body`, run `recovery` (may be null) and try again, `max_attempts`
// attempts in all; the attempt count is the signal "<name>/attempts".
std::shared_ptr<Automaton> retry(const std::string& name, AutomatonPtr body, AutomatonPtr recovery,
                                 int max_attempts);

// Runs `primary`; if it fails, runs `alternative` instead.
std::shared_ptr<Automaton> fallback(const std::string& name, AutomatonPtr primary,
                                    AutomatonPtr alternative);

}  // namespace bimanip::skill
