#include "cfq/world/environment.hpp"

#include <stdexcept>
#include <string>

#include "cfq/world/layout.hpp"

namespace cfq::world {

Environment::Environment(std::shared_ptr<const Layout> layout, long long max_steps)
    : layout_(std::move(layout)),
      num_actions_(layout_->lattice().num_actions()),
      max_steps_(max_steps),
      random_(layout_->scenario().seed) {
  if (max_steps_ < 1) throw std::invalid_argument("max_steps must be >= 1");
}

Observation Environment::reset(std::optional<std::uint64_t> seed) {
  if (seed) random_.reseed(*seed);
  steps_ = 0;
  started_ = true;
  observation_ = do_reset(random_);
  with_state(observation_);
  return observation_;
}

Observation Environment::reset_at(const Vec2& position) {
  steps_ = 0;
  started_ = true;
  observation_ = do_reset_at(position);
  with_state(observation_);
  return observation_;
}

void Environment::reject_unstarted() {
  throw std::logic_error("step() before reset(): an episode starts with reset()");
}

void Environment::reject_action(int action) const {
  throw std::out_of_range("action " + std::to_string(action) + " is not in [0, " +
                          std::to_string(num_actions()) + ")");
}

std::unique_ptr<Environment> make_environment(std::shared_ptr<const Layout> layout) {
  const long long max_steps = layout->scenario().experiment.max_steps;
  const BackendFactory make = layout->backend().make;
  return make(std::move(layout), max_steps);
}

}  // namespace cfq::world
