#include "cfq/learning/q_table.hpp"

namespace cfq::learning {

int greedy_action(const QTable& q, int state, core::Random& random) {
  const double* row = q.data() + static_cast<Eigen::Index>(state) * q.cols();
  const int n = static_cast<int>(q.cols());
  double best = row[0];
  int best_action = 0;
  int ties = 1;
  // One pass, reservoir sampling among the maxima: each of k tied actions is kept with probability 1/k.
  for (int a = 1; a < n; ++a) {
    if (row[a] > best) {
      best = row[a];
      best_action = a;
      ties = 1;
    } else if (row[a] == best) {
      ++ties;
      if (random.below(static_cast<std::uint32_t>(ties)) == 0) best_action = a;
    }
  }
  return best_action;
}

int epsilon_greedy(const QTable& q, int state, double epsilon, core::Random& random) {
  if (epsilon > 0.0 && random.bernoulli(epsilon)) return static_cast<int>(random.below(static_cast<std::uint32_t>(q.cols())));
  return greedy_action(q, state, random);
}

}  // namespace cfq::learning
