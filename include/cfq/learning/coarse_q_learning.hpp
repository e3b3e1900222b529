// Coarse Q-learning on the macro-states (Section 5): the action chosen on entering a macro-state is executed
// at the S level until a macro-state transition; after a collision a random action is executed instead (and
// kept until the next transition or collision), still counted as part of the macro action chosen on entry. At
// the transition Q(m, a^macro) is updated as in Table 1.
#pragma once

#include <memory>

#include "cfq/discretisation/macro_states.hpp"
#include "cfq/learning/learner.hpp"
#include "cfq/learning/macro_action.hpp"
#include "cfq/learning/schedule.hpp"
#include "cfq/learning/tabular_agent.hpp"

namespace cfq::learning {

class CoarseQLearning final : public TabularAgent {
 public:
  CoarseQLearning(std::shared_ptr<const discretisation::MacroStates> macro_states, int num_actions,
                  Schedule alpha, Schedule epsilon);

  EpisodeStats learn_episode(world::Environment& environment, core::Random& random,
                             long long episode) override;
  EpisodeStats greedy_episode(world::Environment& environment, core::Random& random) override;
  [[nodiscard]] std::string_view name() const override { return "coarse-q"; }

 private:
  template <class Env>
  EpisodeStats run(Env& environment, core::Random& random, double alpha, double epsilon, bool learn);

  std::shared_ptr<const discretisation::MacroStates> macro_states_;
};

// learning.algorithm: coarse-q — Q-learning on M with macro actions, no compulsory flow.
[[nodiscard]] Learner coarse_q_learner();

}  // namespace cfq::learning
