// Builds the learner a scenario names (learning.algorithm) from what one environment shares.
#pragma once

#include <memory>

#include "cfq/discretisation/macro_states.hpp"
#include "cfq/learning/agent.hpp"
#include "cfq/learning/compulsory_flow.hpp"
#include "cfq/world/layout.hpp"

namespace cfq::learning {

struct AgentContext {
  std::shared_ptr<const world::Layout> layout;
  std::shared_ptr<const discretisation::MacroStates> macro_states;
  std::shared_ptr<const CompulsoryFlow> flow;  // off-line CFQ only: computed once per environment
};

// The macro-states of the scenario.
[[nodiscard]] std::shared_ptr<const discretisation::MacroStates> make_macro_states(
    const world::Layout& layout);

// On-line CFQ's starting flow: N_TF = N_TF^min + online_epsilon everywhere, so that the flow takes no control
// until the agent's own collisions teach it (Section 5).
[[nodiscard]] CompulsoryFlow make_online_flow(const world::Layout& layout);

[[nodiscard]] std::unique_ptr<Agent> make_agent(const AgentContext& context);

}  // namespace cfq::learning
