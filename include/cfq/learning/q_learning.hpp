// Q-learning on the S lattice with the continuous-time update of Eq. 4 (Munos and Moore):
//   Q(s, a) += alpha [R + gamma^(tau / time_unit) max_a' Q(s', a') - Q(s, a)]
// with R and the discount from the environment's step; no bootstrap after a termination, bootstrap after a
// truncation (a time limit is not the end of the task).
#pragma once

#include "cfq/learning/learner.hpp"
#include "cfq/learning/q_table.hpp"
#include "cfq/learning/schedule.hpp"
#include "cfq/learning/tabular_agent.hpp"

namespace cfq::learning {

class QLearning final : public TabularAgent {
 public:
  QLearning(int num_states, int num_actions, Schedule alpha, Schedule epsilon);

  EpisodeStats learn_episode(world::Environment& environment, core::Random& random,
                             long long episode) override;
  EpisodeStats greedy_episode(world::Environment& environment, core::Random& random) override;
  [[nodiscard]] std::string_view name() const override { return "q"; }

  // Eq. 4 for one step.
  void update(int state, int action, const world::StepResult& step, double alpha) {
    const double bootstrap = step.terminated ? 0.0 : step.discount * max_value(q_, step.observation.state);
    q_(state, action) += alpha * (step.reward + bootstrap - q_(state, action));
  }

 private:
  template <class Env>
  EpisodeStats run(Env& environment, core::Random& random, double alpha, double epsilon, bool learn);
};

// learning.algorithm: q — Q-learning on S, the baseline of Section 5.
[[nodiscard]] Learner q_learning_learner();

}  // namespace cfq::learning
