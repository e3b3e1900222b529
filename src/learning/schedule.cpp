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

Schedule schedule_over(std::string what, const scenario::ScheduleConfig& config, long long episodes,
                       bool initial_may_be_zero) {
  const double decay = config.over_run && episodes > 0
                           ? std::pow(config.decay, static_cast<double>(scenario::paper_episodes) /
                                                        static_cast<double>(episodes))
                           : config.decay;
  return {std::move(what), config.initial, decay, initial_may_be_zero};
}

Schedule learning_alpha(const scenario::Scenario& scenario) {
  return schedule_over("learning.alpha", scenario.learning.alpha, scenario.experiment.episodes, false);
}

Schedule learning_epsilon(const scenario::Scenario& scenario) {
  return schedule_over("learning.epsilon", scenario.learning.epsilon, scenario.experiment.episodes, true);
}

}  // namespace cfq::learning
