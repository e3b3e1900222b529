// The paper's schedules (Section 5): a value that decays multiplicatively each episode,
// value(k) = initial * decay^k (alpha 0.3 x 0.9999^k, epsilon 0.2 x 0.99975^k), by default stretched over the
// run's length (docs/algorithms.md, reading S1).
#pragma once

#include <cmath>
#include <string>

#include "cfq/scenario/config.hpp"

namespace cfq::learning {

class Schedule {
 public:
  // Throws std::invalid_argument naming `what` when initial is outside [min_initial, 1] (open at 0 when
  // initial_may_be_zero is false) or decay outside (0, 1].
  Schedule(std::string what, double initial, double decay, bool initial_may_be_zero);

  [[nodiscard]] double at(long long episode) const {
    return initial_ * std::pow(decay_, static_cast<double>(episode));
  }
  [[nodiscard]] double initial() const { return initial_; }
  [[nodiscard]] double decay() const { return decay_; }

 private:
  double initial_;
  double decay_;
};

// A schedule over a run of `episodes` episodes: with config.over_run (`decay: auto`) the per-episode decay
// is config.decay^(paper_episodes / episodes), the paper's schedule stretched or compressed to the run.
[[nodiscard]] Schedule schedule_over(std::string what, const scenario::ScheduleConfig& config,
                                     long long episodes, bool initial_may_be_zero);

// A scenario's learning.alpha and learning.epsilon as schedules over its experiment.episodes.
[[nodiscard]] Schedule learning_alpha(const scenario::Scenario& scenario);
[[nodiscard]] Schedule learning_epsilon(const scenario::Scenario& scenario);

}  // namespace cfq::learning
