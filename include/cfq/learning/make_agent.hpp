// Builds the learner a scenario names (learning.algorithm, looked up in learning/learners.hpp) from what one
// environment shares.
#pragma once

#include <memory>

#include "cfq/learning/cfq_settings.hpp"  // macro_planning, which the macro-state target depends on
#include "cfq/learning/learner.hpp"

namespace cfq::learning {

// The scenario's macro_states, with an automatic target (`target: auto`) set for the run's length and the
// resolved planning (scenario::automatic_macro_target); what make_macro_states builds and C1-C3's notes cite.
[[nodiscard]] scenario::MacroStatesConfig macro_states_config(const world::Layout& layout);

// The macro-states of the scenario (macro_states_config).
[[nodiscard]] std::shared_ptr<const discretisation::MacroStates> make_macro_states(
    const world::Layout& layout);

// On-line CFQ's starting flow: N_TF = N_TF^min + online_epsilon everywhere, so that the flow takes no control
// until the agent's own collisions teach it (Section 5); with learning.flow.source: file, the flow of that
// file (an earlier task's, learnt in the same environment: the flow "reused for different tasks", Section 3),
// which it goes on learning.
[[nodiscard]] CompulsoryFlow make_online_flow(const world::Layout& layout);

// The registered learner of learning.algorithm, built on `context`.
[[nodiscard]] std::unique_ptr<Agent> make_agent(const AgentContext& context);

}  // namespace cfq::learning
