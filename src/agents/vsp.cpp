#include "bimanip/agents/vsp.hpp"

#include <exception>
#include <nlohmann/json.hpp>

namespace bimanip::agents {

void Vsp::tick(double t_s, Mailbox<SenseReport>& reports) {
  while (auto c = commands.take()) {
    SenseReport r{c->id, c->camera, c->job, t_s, {}};
    try {
      effector::CameraInfo info;
      const effector::Image image = edp_->capture(c->camera, &info);
      r.result = c->run(image, info);
    } catch (const std::exception& e) {
      // A camera that cannot render or a job that throws is a failed reading, not a crash.
      r.result.ok = false;
      r.result.detail = e.what();
    }
    log_->record(t_s, "vsp", "sense",
                 {{"camera", r.camera},
                  {"job", r.job},
                  {"ok", r.result.ok},
                  {"detail", r.result.detail},
                  {"confidence", r.result.confidence}});
    reports.post(std::move(r));
  }
}

}  // namespace bimanip::agents
