// Builds the learner a scenario names (learning.algorithm, looked up in learning/learners.hpp) from what one
// environment shares.
#pragma once

#include <memory>

#include "cfq/learning/learner.hpp"

namespace cfq::learning {

// The macro-states of the scenario.
[[nodiscard]] std::shared_ptr<const discretisation::MacroStates> make_macro_states(
    const world::Layout& layout);

// On-line CFQ's starting flow: N_TF = N_TF^min + online_epsilon everywhere, so that the flow takes no control
// until the agent's own collisions teach it (Section 5).
[[nodiscard]] CompulsoryFlow make_online_flow(const world::Layout& layout);

// The registered learner of learning.algorithm, built on `context`.
[[nodiscard]] std::unique_ptr<Agent> make_agent(const AgentContext& context);

}  // namespace cfq::learning
