// Trajectory traces: one CSV row per decision, for figures and for checking the physics by eye.
#pragma once

#include <filesystem>
#include <functional>

#include "cfq/discretisation/macro_states.hpp"
#include "cfq/world/environment.hpp"

namespace cfq::experiment {

// Chooses an action from the current observation; draws come from the engine it is given.
using Policy = std::function<int(const world::Observation&, core::Random&)>;

[[nodiscard]] Policy random_policy(int num_actions);
[[nodiscard]] Policy constant_policy(int action);

struct TraceSummary {
  long long episodes = 0;
  long long decisions = 0;
  long long reached_goal = 0;
  long long collisions = 0;
};

// Runs `episodes` episodes and writes (atomically) the columns
// episode, t, x, y, vx, vy, cell, macro_state, patch, action, collided, reward
// where t, x, y, vx, vy, cell, macro_state and patch describe the state in which `action` was chosen.
TraceSummary write_trace(world::Environment& environment, const discretisation::MacroStates& macro_states,
                         const Policy& policy, long long episodes, std::uint64_t seed,
                         const std::filesystem::path& file);

}  // namespace cfq::experiment
