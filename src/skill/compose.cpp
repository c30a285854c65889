#include "bimanip/skill/compose.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace bimanip::skill {

namespace {
const Guard& done() {
  static const Guard g = Guard::regions_all("done", Status::Succeeded);
  return g;
}
const Guard& failed() {
  static const Guard g = Guard::regions_any("failed", Status::Failed);
  return g;
}

std::shared_ptr<SignalSpace> common_space(const std::string& name,
                                          const std::vector<AutomatonPtr>& parts) {
  std::shared_ptr<SignalSpace> space;
  for (const auto& p : parts) {
    if (!p) continue;
    if (space && p->space() != space) {
      throw std::invalid_argument(
          fmt::format("{}: part '{}' uses another signal space", name, p->name()));
    }
    space = p->space();
  }
  if (!space) throw std::invalid_argument(fmt::format("{}: nothing to compose", name));
  return space;
}
}  // namespace

std::shared_ptr<Automaton> sequence(const std::string& name,
                                    const std::vector<AutomatonPtr>& steps) {
  for (const auto& s : steps) {
    if (!s) throw std::invalid_argument(fmt::format("{}: null step", name));
  }
  auto a = std::make_shared<Automaton>(name, common_space(name, steps), "sequence");
  a->terminal("succeeded", ModeKind::Success).terminal("failed", ModeKind::Failure);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    names.push_back(fmt::format("{}_{}", i + 1, steps[i]->name()));
    a->mode(names.back(), steps[i]->description()).region(names.back(), steps[i]);
  }
  for (std::size_t i = 0; i < steps.size(); ++i) {
    a->edge(names[i], i + 1 < steps.size() ? names[i + 1] : "succeeded", done());
    a->edge(names[i], "failed", failed());
  }
  a->initial(names.front());
  return a;
}

std::shared_ptr<Automaton> parallel_phases(
    const std::string& name, const std::vector<std::pair<AutomatonPtr, AutomatonPtr>>& phases) {
  std::vector<AutomatonPtr> parts;
  for (const auto& [a1, a2] : phases) {
    if (!a1 && !a2) throw std::invalid_argument(fmt::format("{}: a phase with no skill", name));
    parts.push_back(a1);
    parts.push_back(a2);
  }
  if (phases.empty()) throw std::invalid_argument(fmt::format("{}: no phases", name));
  auto a = std::make_shared<Automaton>(name, common_space(name, parts),
                                       "two arms in phases with barriers");
  a->terminal("succeeded", ModeKind::Success).terminal("failed", ModeKind::Failure);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < phases.size(); ++i) {
    names.push_back(fmt::format("phase{}", i + 1));
    a->mode(names.back(), "both arms, then a barrier");
    if (phases[i].first) a->region(names.back(), phases[i].first);
    if (phases[i].second) a->region(names.back(), phases[i].second);
  }
  for (std::size_t i = 0; i < phases.size(); ++i) {
    a->edge(names[i], i + 1 < phases.size() ? names[i + 1] : "succeeded", done().named("barrier"));
    a->edge(names[i], "failed", failed());
  }
  a->initial(names.front());
  return a;
}

std::shared_ptr<Automaton> retry(const std::string& name, AutomatonPtr body, AutomatonPtr recovery,
                                 int max_attempts) {
  if (!body) throw std::invalid_argument(fmt::format("{}: null body", name));
  if (max_attempts < 1)
    throw std::invalid_argument(fmt::format("{}: max_attempts must be >= 1", name));
  auto space = common_space(name, {body, recovery});
  auto a = std::make_shared<Automaton>(name, space,
                                       fmt::format("retry up to {} attempts", max_attempts));
  const auto attempts = space->declare<double>(name + "/attempts", "", SignalOrigin::Internal,
                                               "attempts made so far");
  a->mode("begin", "reset the attempt count")
      .mode("attempt", body->description())
      .region("attempt", body)
      .terminal("succeeded", ModeKind::Success)
      .terminal("failed", ModeKind::Failure);
  a->edge("begin", "attempt", Guard::always("start"),
          Reset{"attempts := 1", {attempts}, [attempts](State& x) { x.set(attempts, 1.0); }});
  a->edge("attempt", "succeeded", done());
  const Guard more = Guard::below("attempts_left", attempts, max_attempts - 0.5);
  const Reset count{"attempts += 1", {attempts}, [attempts](State& x) {
                      x.set(attempts, x.get(attempts) + 1.0);
                    }};
  if (recovery) {
    a->mode("recover", recovery->description()).region("recover", recovery);
    a->edge("attempt", "recover", (failed() && more).named("failed_retry"));
    a->edge("recover", "attempt", done().named("recovered"), count);
    a->edge("recover", "failed", failed().named("recovery_failed"));
  } else {
    a->edge("attempt", "attempt", (failed() && more).named("failed_retry"), count);
  }
  a->edge("attempt", "failed", failed().named("attempts_exhausted"));
  a->initial("begin");
  return a;
}

std::shared_ptr<Automaton> fallback(const std::string& name, AutomatonPtr primary,
                                    AutomatonPtr alternative) {
  if (!primary || !alternative) throw std::invalid_argument(fmt::format("{}: null part", name));
  auto a =
      std::make_shared<Automaton>(name, common_space(name, {primary, alternative}), "fallback");
  a->mode("primary", primary->description())
      .region("primary", primary)
      .mode("alternative", alternative->description())
      .region("alternative", alternative)
      .terminal("succeeded", ModeKind::Success)
      .terminal("failed", ModeKind::Failure);
  a->edge("primary", "succeeded", done());
  a->edge("primary", "alternative", failed().named("primary_failed"));
  a->edge("alternative", "succeeded", done());
  a->edge("alternative", "failed", failed());
  a->initial("primary");
  return a;
}

}  // namespace bimanip::skill
