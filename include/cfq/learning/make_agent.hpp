// Builds the learner a scenario names (learning.algorithm, looked up in learning/learners.hpp) from what one
// environment shares.
#pragma once

#include <memory>

#include "cfq/learning/cfq_settings.hpp"  // macro_planning and macro_states_config
#include "cfq/learning/learner.hpp"

namespace cfq::learning {

// On-line CFQ's starting flow: N_TF = N_TF^min + online_epsilon everywhere, so that the flow takes no control
// until the agent's own collisions teach it (Section 5); with learning.flow.source: file, the flow of that
// file (an earlier task's, learnt in the same environment: the flow "reused for different tasks", Section 3),
// which it goes on learning.
[[nodiscard]] CompulsoryFlow make_online_flow(const world::Layout& layout);

// The registered learner of learning.algorithm, built on `context`.
[[nodiscard]] std::unique_ptr<Agent> make_agent(const AgentContext& context);

}  // namespace cfq::learning
