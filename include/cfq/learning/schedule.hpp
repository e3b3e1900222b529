// The paper's schedules (Section 5): a value that decays multiplicatively each episode,
// value(k) = initial * decay^k (alpha 0.3 x 0.9999^k, epsilon 0.2 x 0.99975^k).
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

// A scenario's learning.alpha and learning.epsilon as schedules.
[[nodiscard]] Schedule learning_alpha(const scenario::LearningConfig& learning);
[[nodiscard]] Schedule learning_epsilon(const scenario::LearningConfig& learning);

}  // namespace cfq::learning
