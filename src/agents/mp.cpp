#include "bimanip/agents/mp.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

namespace bimanip::agents {

std::string RunFailure::to_string() const {
  return fmt::format("stage '{}' phase '{}' failed at t={:.3f} s: {} {} [{}]: {}", stage, phase,
                     t_s, process, skill, guard, cause);
}

void Mp::fail(RunFailure f) {
  log_->record(f.t_s, "mp", "failure",
               {{"stage", f.stage},
                {"phase", f.phase},
                {"process", f.process},
                {"skill", f.skill},
                {"guard", f.guard},
                {"cause", f.cause}});
  result_.failure = std::move(f);
  result_.finished = true;
  result_.success = false;
}

void Mp::abort(double t_s, const std::string& guard, const std::string& why) {
  if (result_.finished) return;
  RunFailure f{t_s,
               current_ ? current_->phase.stage : "",
               current_ ? current_->phase.name : "",
               "mp",
               "",
               guard,
               why};
  fail(std::move(f));
}

void Mp::begin_next(double t_s, std::array<Ecp*, 2> ecps, Vsp& vsp) {
  std::optional<Phase> phase;
  try {
    phase = task_->next(current_ ? &*current_ : nullptr);
  } catch (const TaskFailure& e) {
    fail({t_s, e.stage(), current_ ? current_->phase.name : "", "mp", "", e.check(), e.what()});
    return;
  }
  if (!phase) {
    log_->record(t_s, "mp", "done", {{"phases", result_.phases_done}});
    result_.finished = true;
    result_.success = true;
    return;
  }
  if (!current_ || current_->phase.stage != phase->stage)
    log_->record(t_s, "mp", "stage", {{"stage", phase->stage}});
  log_->record(t_s, "mp", "phase", {{"stage", phase->stage}, {"phase", phase->name}});
  current_ = PhaseOutcome{*phase, {}, {}, t_s, t_s};
  outstanding_ = 0;
  for (ArmSkill& s : phase->skills) {
    s.command.id = next_id_++;
    ecps[index(s.arm)]->commands.post(s.command);
    ++outstanding_;
  }
  for (SenseCommand& c : phase->senses) {
    c.id = next_id_++;
    vsp.commands.post(c);
    ++outstanding_;
  }
  current_->phase = std::move(*phase);
}

void Mp::collect(double t_s, std::array<Ecp*, 2> ecps) {
  while (auto r = skill_reports.take()) {
    --outstanding_;
    ++result_.skills_done;
    if (r->status != skill::Status::Succeeded && !pending_failure_) {
      pending_failure_ =
          RunFailure{r->t_end_s,
                     current_->phase.stage,
                     current_->phase.name,
                     fmt::format("ecp{}", index(r->arm) + 1),
                     r->label.empty() ? r->skill : fmt::format("{} ({})", r->skill, r->label),
                     r->guard,
                     r->failure};
      // The other arm lets go through its halting path before the run ends.
      for (Ecp* e : ecps)
        if (e->busy() || !e->commands.empty()) e->halts.post({fmt::format("{} failed", r->skill)});
    }
    current_->skills.push_back(std::move(*r));
  }
  while (auto r = sense_reports.take()) {
    --outstanding_;
    current_->senses.push_back(std::move(*r));
  }
  (void)t_s;
}

void Mp::tick(double t_s, std::array<Ecp*, 2> ecps, Vsp& vsp) {
  if (result_.finished) return;
  if (!started_) {
    started_ = true;
    begin_next(t_s, ecps, vsp);
    return;
  }
  collect(t_s, ecps);
  if (outstanding_ > 0) return;
  if (pending_failure_) {
    fail(std::move(*pending_failure_));
    return;
  }
  current_->t_end_s = t_s;
  ++result_.phases_done;
  begin_next(t_s, ecps, vsp);
}

}  // namespace bimanip::agents
