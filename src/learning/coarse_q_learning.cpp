#include "cfq/learning/coarse_q_learning.hpp"

#include <stdexcept>

#include "cfq/learning/cfq_settings.hpp"
#include "cfq/world/dispatch.hpp"

namespace cfq::learning {

CoarseQLearning::CoarseQLearning(std::shared_ptr<const discretisation::MacroStates> macro_states,
                                 int num_actions, Schedule alpha, Schedule epsilon)
    : TabularAgent(macro_states->count(), num_actions, alpha, epsilon),
      macro_states_(std::move(macro_states)) {
  if (macro_states_->count() < 1 || num_actions < 1)
    throw std::invalid_argument("coarse Q-learning needs states and actions");
}

template <class Env>
EpisodeStats CoarseQLearning::run(Env& environment, core::Random& random, double alpha, double epsilon,
                                  bool learn) {
  const int num_actions = static_cast<int>(q_.cols());
  int m = macro_states_->of(environment.reset(random()).cell);
  MacroAction macro;
  macro.start(m, epsilon_greedy(q_, m, epsilon, random));
  int action = macro.action;
  while (true) {
    const world::StepResult step = environment.step(action);
    macro.add(step);
    const int next = macro_states_->of(step.observation.cell);
    if (step.terminated) {
      if (learn) update_macro(q_, macro, -1, alpha);
      return environment.outcome();
    }
    // A cell outside every macro-state (a wall cell under the robot's centre) changes nothing.
    if (next >= 0 && next != m) {
      if (learn) update_macro(q_, macro, next, alpha);
      m = next;
      macro.start(m, epsilon_greedy(q_, m, epsilon, random));
      action = macro.action;
    } else if (step.collided) {
      action = static_cast<int>(random.below(static_cast<std::uint32_t>(num_actions)));
    }
    if (step.truncated) {
      if (learn && macro.steps > 0) update_macro(q_, macro, m, alpha);
      return environment.outcome();
    }
  }
}

EpisodeStats CoarseQLearning::learn_episode(world::Environment& environment, core::Random& random,
                                            long long episode) {
  return world::dispatch(environment, [&](auto& env) {
    return run(env, random, alpha_.at(episode), epsilon_.at(episode), true);
  });
}

EpisodeStats CoarseQLearning::greedy_episode(world::Environment& environment, core::Random& random) {
  return world::dispatch(environment, [&](auto& env) { return run(env, random, 0.0, 0.0, false); });
}

Learner coarse_q_learner() {
  LearnerTraits traits;
  traits.tables_on_macro_states = true;
  return {"coarse-q", "Q-learning on M with macro actions", traits,
          [](const AgentContext& context) -> std::unique_ptr<Agent> {
            return std::make_unique<CoarseQLearning>(context.macro_states, context.layout->num_actions(),
                                                     learning_alpha(context.layout->scenario()),
                                                     learning_epsilon(context.layout->scenario()));
          },
          macro_state_settings};
}

}  // namespace cfq::learning
