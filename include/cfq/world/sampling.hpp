// The sampled part of constraint C2 (Section 2.2): drive random decisions through a backend and check that
// every S transition reaches a neighbouring cell.
#pragma once

#include <string>
#include <vector>

#include "cfq/world/environment.hpp"

namespace cfq::world {

struct TransitionSample {
  long long decisions = 0;
  long long same_cell =
      0;  // decisions that ended in the cell they started from (held to max_interval, blocked)
  long long violations = 0;  // decisions that ended in a cell that is not a neighbour
  long long episodes = 0;
  std::vector<std::string> examples;  // the first violations, described
};

// `decisions` uniformly random actions, resetting at each episode's end. Draws come from `random`.
[[nodiscard]] TransitionSample sample_transitions(Environment& environment, long long decisions,
                                                  core::Random& random);

}  // namespace cfq::world
