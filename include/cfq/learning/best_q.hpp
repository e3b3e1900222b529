// The paper's "Best Q-learning" reference (Section 5): Q-learning on S for `episodes` episodes finds a "best
// policy", which is then applied for `eval_episodes` episodes (still updating, reading B1); the result is the
// mean number of steps. The paper averages it over 200 runs (the experiment runner does, one call per run).
#pragma once

#include <memory>

#include "cfq/scenario/config.hpp"
#include "cfq/world/layout.hpp"

namespace cfq::learning {

struct BestQRun {
  double mean_steps = 0.0;        // over the greedy evaluation episodes
  double reached_fraction = 0.0;  // of evaluation episodes that reached the goal before the step cap
};

[[nodiscard]] BestQRun best_q_run(std::shared_ptr<const world::Layout> layout,
                                  const scenario::BestQConfig& config, std::uint64_t seed);

}  // namespace cfq::learning
