#include "bimanip/agents/ecp.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "bimanip/skill/export.hpp"
#include "bimanip/skill/library/skill_definition.hpp"

namespace bimanip::agents {
namespace {

// The executor's view of the cell from an ECP: it senses, but its servo steps are the EDP's, so
// they do nothing here.
class EcpEnvironment final : public skill::Environment {
 public:
  explicit EcpEnvironment(skill::library::CellIo& io) : io_(&io) {}
  void sense(skill::State& x) override { io_->sense(x); }
  void servo_step() override {}
  [[nodiscard]] double servo_period_s() const override { return io_->servo_period_s(); }

 private:
  skill::library::CellIo* io_;
};

// Forwards the executor's automaton events to the run's log in sim time, and counts the edges
// that fired by name.
class LogTrace final : public skill::TraceSink {
 public:
  LogTrace(EventLog& log, std::string process, double t0)
      : log_(&log), process_(std::move(process)), t0_(t0) {}
  void record(const skill::TraceEvent& e) override {
    if (e.kind == skill::TraceEvent::Kind::Edge) {
      ++edges_fired[e.edge];
      edges_last_s[e.edge] = t0_ + e.t;
    }
    log_->record_skill_event(process_, t0_, e);
  }
  std::map<std::string, int> edges_fired;
  std::map<std::string, double> edges_last_s;

 private:
  EventLog* log_;
  std::string process_;
  double t0_;
};

// The command's automaton from the skill library; bad parameters throw ParameterError naming
// them (reported as the skill's failure).
std::shared_ptr<const skill::Automaton> build(skill::library::CellIo& io, Arm arm,
                                              const SkillCommand& c) {
  return skill::library::find_skill(c.skill).build(io, arm, c.parameters);
}

}  // namespace

struct Ecp::Running {
  SkillCommand command;
  double t_start = 0.0;
  EcpEnvironment env;
  LogTrace trace;
  skill::Executor executor;
  std::string halt_reason;
  Running(SkillCommand c, std::shared_ptr<const skill::Automaton> automaton, double t,
          skill::library::CellIo& io, EventLog& log, const std::string& process, int servo_steps)
      : command(std::move(c)),
        t_start(t),
        env(io),
        trace(log, process, t),
        executor(std::move(automaton), &env, options(servo_steps, io, &trace)) {}
  static skill::ExecutorOptions options(int servo_steps, const skill::library::CellIo& io,
                                        skill::TraceSink* trace) {
    skill::ExecutorOptions o;
    o.servo_steps_per_macro = servo_steps;
    o.macro_step_s = servo_steps * io.servo_period_s();
    o.trace = trace;
    return o;
  }
};

Ecp::Ecp(Arm arm, skill::library::CellIo& io, EventLog& log, int servo_steps_per_macro)
    : arm_(arm),
      name_(fmt::format("ecp{}", index(arm) + 1)),
      io_(&io),
      log_(&log),
      servo_steps_(servo_steps_per_macro) {}

Ecp::~Ecp() = default;

bool Ecp::start(SkillCommand command, double t_s, Mailbox<SkillReport>& reports) {
  std::shared_ptr<const skill::Automaton> automaton;
  std::string refused;
  try {
    automaton = build(*io_, arm_, command);
  } catch (const std::invalid_argument& e) {  // an unknown skill, a bad parameter
    refused = e.what();
  }
  nlohmann::json start = {{"id", command.id}, {"skill", command.skill}, {"label", command.label}};
  // The automaton as built, so that a replay shows the modes and edges the run did not take too.
  if (automaton) start["automaton"] = skill::to_outline_json(*automaton);
  log_->record(t_s, name_, "skill_start", start);
  if (!automaton) {
    SkillReport r{command.id, arm_, command.skill, command.label, skill::Status::Failed,
                  t_s,        t_s,  "parameters",  refused,       {}};
    log_->record(t_s, name_, "skill_end",
                 {{"id", r.id},
                  {"skill", r.skill},
                  {"status", "failed"},
                  {"guard", r.guard},
                  {"failure", r.failure}});
    reports.post(std::move(r));
    return false;
  }
  running_ = std::make_unique<Running>(std::move(command), std::move(automaton), t_s, *io_, *log_,
                                       name_, servo_steps_);
  return true;
}

void Ecp::tick(double t_s, Mailbox<SkillReport>& reports) {
  while (auto h = halts.take()) {
    if (running_ && running_->halt_reason.empty()) {
      running_->halt_reason = h->reason;
      running_->executor.request_halt();
    }
    // Skills not yet started end as halted without running.
    while (auto c = commands.take()) {
      reports.post({c->id,
                    arm_,
                    c->skill,
                    c->label,
                    skill::Status::Halted,
                    t_s,
                    t_s,
                    h->reason,
                    "halted before it started: " + h->reason,
                    {}});
    }
  }
  if (!running_) {
    auto c = commands.take();
    if (!c || !start(std::move(*c), t_s, reports)) return;
  }
  if (running_->halt_reason.empty() && t_s - running_->t_start > running_->command.timeout_s) {
    running_->halt_reason = fmt::format("ecp timeout after {:g} s", running_->command.timeout_s);
    running_->executor.request_halt();
  }
  running_->executor.step();
  if (skill::is_terminal(running_->executor.status()))
    finish(t_s + running_->executor.macro_step_s(), reports);
}

void Ecp::finish(double t_s, Mailbox<SkillReport>& reports) {
  const skill::Executor& ex = running_->executor;
  SkillReport r;
  r.id = running_->command.id;
  r.arm = arm_;
  r.skill = running_->command.skill;
  r.label = running_->command.label;
  r.edges_fired = running_->trace.edges_fired;
  r.edges_last_s = running_->trace.edges_last_s;
  r.status = ex.status();
  r.t_start_s = running_->t_start;
  r.t_end_s = t_s;
  if (const skill::FailureCause* cause = ex.failure()) {
    r.guard = cause->root_cause().what;
    r.failure = cause->to_string();
  } else if (r.status == skill::Status::Halted) {
    r.guard = running_->halt_reason;
    r.failure = "halted: " + running_->halt_reason;
  }
  log_->record(t_s, name_, "skill_end",
               {{"id", r.id},
                {"skill", r.skill},
                {"label", r.label},
                {"status", std::string(skill::to_string(r.status))},
                {"guard", r.guard},
                {"failure", r.failure}});
  reports.post(std::move(r));
  running_.reset();
}

}  // namespace bimanip::agents
