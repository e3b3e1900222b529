#include "cfq/learning/q_learning.hpp"

#include <stdexcept>

#include "cfq/world/dispatch.hpp"

namespace cfq::learning {

QLearning::QLearning(int num_states, int num_actions, Schedule alpha, Schedule epsilon)
    : TabularAgent(num_states, num_actions, alpha, epsilon) {
  if (num_states < 1 || num_actions < 1)
    throw std::invalid_argument("Q-learning needs at least one state and action");
}

template <class Env>
EpisodeStats QLearning::run(Env& environment, core::Random& random, double alpha, double epsilon,
                            bool learn) {
  int state = environment.reset(random()).state;
  while (true) {
    const int action = epsilon_greedy(q_, state, epsilon, random);
    const world::StepResult step = environment.step(action);
    if (learn) update(state, action, step, alpha);
    if (step.terminated || step.truncated) return environment.outcome();
    state = step.observation.state;
  }
}

EpisodeStats QLearning::learn_episode(world::Environment& environment, core::Random& random,
                                      long long episode) {
  return world::dispatch(environment, [&](auto& env) {
    return run(env, random, alpha_.at(episode), epsilon_.at(episode), true);
  });
}

EpisodeStats QLearning::greedy_episode(world::Environment& environment, core::Random& random) {
  return world::dispatch(environment, [&](auto& env) { return run(env, random, 0.0, 0.0, false); });
}

Learner q_learning_learner() {
  return {"q", "Q-learning on S", {}, [](const AgentContext& context) -> std::unique_ptr<Agent> {
            const world::Layout& layout = *context.layout;
            return std::make_unique<QLearning>(layout.num_states(), layout.num_actions(),
                                               learning_alpha(layout.scenario()),
                                               learning_epsilon(layout.scenario()));
          }};
}

}  // namespace cfq::learning
