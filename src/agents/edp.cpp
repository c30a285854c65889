#include "bimanip/agents/edp.hpp"

namespace bimanip::agents {

void Edp::advance(int servo_steps) {
  for (int i = 0; i < servo_steps; ++i) {
    io_->servo_step();
    ++steps_;
    if (sampler_) sampler_(io_->hardware());
  }
}

}  // namespace bimanip::agents
