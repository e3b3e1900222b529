#include "cfq/learning/schedule.hpp"

#include <stdexcept>

namespace cfq::learning {

Schedule::Schedule(std::string what, double initial, double decay, bool initial_may_be_zero)
    : initial_(initial), decay_(decay) {
  const bool initial_ok =
      initial_may_be_zero ? (initial >= 0.0 && initial <= 1.0) : (initial > 0.0 && initial <= 1.0);
  if (!initial_ok) {
    throw std::invalid_argument(what + ".initial must be in " + (initial_may_be_zero ? "[0, 1]" : "(0, 1]") +
                                ", got " + std::to_string(initial));
  }
  if (!(decay > 0.0 && decay <= 1.0)) {
    throw std::invalid_argument(what + ".decay must be in (0, 1], got " + std::to_string(decay));
  }
}

Schedule learning_alpha(const scenario::LearningConfig& learning) {
  return {"learning.alpha", learning.alpha.initial, learning.alpha.decay, false};
}

Schedule learning_epsilon(const scenario::LearningConfig& learning) {
  return {"learning.epsilon", learning.epsilon.initial, learning.epsilon.decay, true};
}

}  // namespace cfq::learning
