#pragma once
// The manipulation planner's brute force for the tests: every initial grasp, turn option and
// transition choice along a short sequence; the DP must find its best time.

#include <algorithm>
#include <limits>
#include <vector>

#include "bimanip/task/planning_cell.hpp"
#include "bimanip/task/transition.hpp"
#include "bimanip/task/turn_option.hpp"

namespace bimanip::test {

class Exhaustive {
 public:
  Exhaustive(const task::PlanningCell& cell, const std::vector<cube::FaceTurn>& moves)
      : cell_(cell), moves_(moves) {}

  double best() {
    std::vector<task::Transition> initial;
    for (const auto& c : cell_.turn_ready(moves_[0].face)) {
      task::enumerate_initial(cell_, c, initial);
      for (const auto& t : initial) turn(0, c, t.cost_s);
    }
    return best_;
  }
  long paths() const { return paths_; }

 private:
  void turn(std::size_t k, const task::CellConfig& before, double cost) {
    std::vector<task::TurnOption> options;
    task::enumerate_turns(cell_, before, moves_[k], options);
    for (const auto& opt : options) {
      const double c = cost + opt.cost_s;
      if (k + 1 == moves_.size()) {
        ++paths_;
        if (const auto release = task::final_release(cell_, opt.after))
          best_ = std::min(best_, c + release->cost_s);
        continue;
      }
      std::vector<task::Transition> transitions;
      for (const auto& next : cell_.turn_ready(moves_[k + 1].face)) {
        task::enumerate_transitions(cell_, opt.after, next, transitions);
        for (const auto& t : transitions) turn(k + 1, next, c + t.cost_s);
      }
    }
  }

  const task::PlanningCell& cell_;
  const std::vector<cube::FaceTurn>& moves_;
  double best_ = std::numeric_limits<double>::infinity();
  long paths_ = 0;
};

}  // namespace bimanip::test
