// What the baselines that learn nothing (planner.hpp, ground_planner.hpp) share: an episode under a policy
// that maps an observation to an action, and that policy written as a table over S for the figures.
#pragma once

#include <filesystem>
#include <functional>

#include "cfq/learning/agent.hpp"

namespace cfq::learning {

// One episode from a reset drawn from `random`, each decision by `action_at(observation)`. A template so that
// the hot loop calls the policy directly.
template <class Policy>
EpisodeStats follow_policy(world::Environment& environment, core::Random& random, const Policy& action_at) {
  EpisodeStats stats;
  world::Observation observation = environment.reset(random());
  while (true) {
    const world::StepResult step = environment.step(action_at(observation));
    record(stats, step);
    if (step.terminated || step.truncated) return stats;
    observation = step.observation;
  }
}

// The policy as a Q table over S, 1 for the action it takes from each planned cell's centre at rest (the
// at-rest state of the cell, world::Layout::rest_state), so that the figures draw it like a learnt table's.
void save_policy_table(const world::Layout& layout, const std::function<bool(int)>& planned,
                       const std::function<int(const world::Observation&)>& action_at,
                       const std::filesystem::path& file);

}  // namespace cfq::learning
