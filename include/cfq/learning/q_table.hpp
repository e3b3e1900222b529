// Dense action-value tables: row-major (states x actions) so that a state's row is contiguous and its max is
// cheap.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string_view>

#include "cfq/core/random.hpp"

namespace cfq::learning {

using QTable = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// An action of maximal value, chosen uniformly among equal maxima (never "the first index": with a
// zero-initialised table that would send every agent along action 0). Inline: it runs at every decision.
[[nodiscard]] inline int greedy_action(const QTable& q, int state, core::Random& random) {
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

// With probability epsilon a uniformly random action, else greedy_action.
[[nodiscard]] inline int epsilon_greedy(const QTable& q, int state, double epsilon, core::Random& random) {
  if (epsilon > 0.0 && random.bernoulli(epsilon)) {
    return static_cast<int>(random.below(static_cast<std::uint32_t>(q.cols())));
  }
  return greedy_action(q, state, random);
}

[[nodiscard]] inline double max_value(const QTable& q, int state) {
  const double* row = q.data() + static_cast<Eigen::Index>(state) * q.cols();
  double best = row[0];
  for (Eigen::Index a = 1; a < q.cols(); ++a) best = std::max(best, row[a]);
  return best;
}

// A set of actions as bits (action a is bit a; at most 32 actions): the choices a rule leaves open.
using ActionSet = std::uint32_t;
[[nodiscard]] constexpr ActionSet all_actions(int num_actions) {
  return num_actions >= 32 ? ~ActionSet{0} : (ActionSet{1} << num_actions) - 1;
}
[[nodiscard]] constexpr bool contains(ActionSet set, int action) {
  return ((set >> action) & 1U) != 0;
}

// greedy_action, max_value and epsilon_greedy over the actions of a non-empty set only.
[[nodiscard]] inline int greedy_action_among(const QTable& q, int state, ActionSet set,
                                             core::Random& random) {
  const double* row = q.data() + static_cast<Eigen::Index>(state) * q.cols();
  int best_action = -1;
  double best = 0.0;
  int ties = 0;
  for (int a = 0; a < static_cast<int>(q.cols()); ++a) {
    if (!contains(set, a)) continue;
    if (best_action < 0 || row[a] > best) {
      best = row[a];
      best_action = a;
      ties = 1;
    } else if (row[a] == best && random.below(static_cast<std::uint32_t>(++ties)) == 0) {
      best_action = a;
    }
  }
  return best_action;
}

[[nodiscard]] inline double max_value_among(const QTable& q, int state, ActionSet set) {
  const double* row = q.data() + static_cast<Eigen::Index>(state) * q.cols();
  double best = -std::numeric_limits<double>::infinity();
  for (int a = 0; a < static_cast<int>(q.cols()); ++a) {
    if (contains(set, a)) best = std::max(best, row[a]);
  }
  return best;
}

[[nodiscard]] inline int epsilon_greedy_among(const QTable& q, int state, double epsilon, ActionSet set,
                                              core::Random& random) {
  if (epsilon > 0.0 && random.bernoulli(epsilon)) {
    const int count = std::popcount(set & all_actions(static_cast<int>(q.cols())));
    int pick = static_cast<int>(random.below(static_cast<std::uint32_t>(count)));
    for (int a = 0; a < static_cast<int>(q.cols()); ++a) {
      if (contains(set, a) && pick-- == 0) return a;
    }
  }
  return greedy_action_among(q, state, set, random);
}

// A table as text: the line `cfq-table 1 KIND ROWS COLS`, then one line of values per row, 17 significant
// digits (a double reads back exactly). Written atomically.
void save_table(const QTable& table, std::string_view kind, const std::filesystem::path& file);
// Throws std::runtime_error when the file is unreadable, of another kind or of another shape.
[[nodiscard]] QTable load_table(std::string_view kind, Eigen::Index rows, Eigen::Index cols,
                                const std::filesystem::path& file);

}  // namespace cfq::learning
