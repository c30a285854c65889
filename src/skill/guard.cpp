#include "bimanip/skill/guard.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace bimanip::skill {

std::string_view to_string(Status status) {
  switch (status) {
    case Status::Idle:
      return "idle";
    case Status::Running:
      return "running";
    case Status::Halting:
      return "halting";
    case Status::Succeeded:
      return "succeeded";
    case Status::Failed:
      return "failed";
    case Status::Halted:
      return "halted";
  }
  return "?";
}

namespace {
std::string unit_suffix(SignalRef s) { return s.info->unit.empty() ? "" : " " + s.info->unit; }

std::vector<SignalRef> merged(const std::vector<SignalRef>& a, const std::vector<SignalRef>& b) {
  std::vector<SignalRef> out = a;
  for (SignalRef s : b) {
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  }
  return out;
}
}  // namespace

Guard::Guard(std::string name, std::string text, std::vector<SignalRef> reads, Predicate predicate,
             bool reads_regions)
    : name_(std::move(name)),
      text_(std::move(text)),
      reads_(std::move(reads)),
      predicate_(std::move(predicate)),
      reads_regions_(reads_regions) {}

Guard Guard::named(std::string name) const {
  Guard g = *this;
  g.name_ = std::move(name);
  return g;
}

Guard Guard::above(std::string name, Signal<double> s, double threshold) {
  return Guard(std::move(name), fmt::format("{} > {:g}{}", s.name(), threshold, unit_suffix(s)),
               {s}, [s, threshold](const GuardContext& c) { return c.x.get(s) > threshold; });
}

Guard Guard::below(std::string name, Signal<double> s, double threshold) {
  return Guard(std::move(name), fmt::format("{} < {:g}{}", s.name(), threshold, unit_suffix(s)),
               {s}, [s, threshold](const GuardContext& c) { return c.x.get(s) < threshold; });
}

Guard Guard::abs_above(std::string name, Signal<double> s, double threshold) {
  return Guard(std::move(name), fmt::format("|{}| > {:g}{}", s.name(), threshold, unit_suffix(s)),
               {s},
               [s, threshold](const GuardContext& c) { return std::abs(c.x.get(s)) > threshold; });
}

Guard Guard::norm_above(std::string name, Signal<Eigen::Vector3d> s, double threshold) {
  return Guard(std::move(name), fmt::format("‖{}‖ > {:g}{}", s.name(), threshold, unit_suffix(s)),
               {s}, [s, threshold](const GuardContext& c) {
                 return c.x.get(s).squaredNorm() > threshold * threshold;
               });
}

Guard Guard::is_true(std::string name, Signal<bool> s) {
  return Guard(std::move(name), s.name(), {s}, [s](const GuardContext& c) { return c.x.get(s); });
}

Guard Guard::is_false(std::string name, Signal<bool> s) {
  return Guard(std::move(name), "not " + s.name(), {s},
               [s](const GuardContext& c) { return !c.x.get(s); });
}

Guard Guard::after(std::string name, double seconds) {
  Guard g(std::move(name), fmt::format("time in mode >= {:g} s", seconds), {},
          [seconds](const GuardContext& c) { return c.time_in_mode_s >= seconds - 1e-9; });
  g.reads_timer_ = true;
  return g;
}

Guard Guard::always(std::string name) {
  Guard g(std::move(name), "true", {}, [](const GuardContext&) { return true; });
  g.unconditional_ = true;
  return g;
}

Guard Guard::regions_all(std::string name, Status status) {
  return Guard(
      std::move(name), fmt::format("all regions {}", to_string(status)), {},
      [status](const GuardContext& c) {
        return !c.regions.empty() && std::all_of(c.regions.begin(), c.regions.end(),
                                                 [&](Status s) { return s == status; });
      },
      true);
}

Guard Guard::regions_any(std::string name, Status status) {
  return Guard(
      std::move(name), fmt::format("any region {}", to_string(status)), {},
      [status](const GuardContext& c) {
        return std::any_of(c.regions.begin(), c.regions.end(),
                           [&](Status s) { return s == status; });
      },
      true);
}

Guard Guard::custom(std::string name, std::string text, std::vector<SignalRef> reads,
                    Predicate predicate) {
  return Guard(std::move(name), std::move(text), std::move(reads), std::move(predicate));
}

Guard operator&&(const Guard& a, const Guard& b) {
  Guard g(
      a.name_ + "_and_" + b.name_, "(" + a.text_ + ") and (" + b.text_ + ")",
      merged(a.reads_, b.reads_),
      [pa = a.predicate_, pb = b.predicate_](const GuardContext& c) { return pa(c) && pb(c); },
      a.reads_regions_ || b.reads_regions_);
  g.reads_timer_ = a.reads_timer_ || b.reads_timer_;
  return g;
}

Guard operator||(const Guard& a, const Guard& b) {
  Guard g(
      a.name_ + "_or_" + b.name_, "(" + a.text_ + ") or (" + b.text_ + ")",
      merged(a.reads_, b.reads_),
      [pa = a.predicate_, pb = b.predicate_](const GuardContext& c) { return pa(c) || pb(c); },
      a.reads_regions_ || b.reads_regions_);
  g.reads_timer_ = a.reads_timer_ || b.reads_timer_;
  return g;
}

Guard operator!(const Guard& a) {
  Guard g(
      "not_" + a.name_, "not (" + a.text_ + ")", a.reads_,
      [pa = a.predicate_](const GuardContext& c) { return !pa(c); }, a.reads_regions_);
  g.reads_timer_ = a.reads_timer_;
  return g;
}

}  // namespace bimanip::skill
