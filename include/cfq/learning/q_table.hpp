// Dense action-value tables: row-major (states x actions) so that a state's row is contiguous and its max is cheap.
#pragma once

#include <Eigen/Core>

#include "cfq/core/random.hpp"

namespace cfq::learning {

using QTable = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using QRow = Eigen::Block<const QTable, 1, Eigen::Dynamic, true>;

// An action of maximal value, chosen uniformly among equal maxima (never "the first index": with a zero-initialised
// table that would send every agent along action 0).
[[nodiscard]] int greedy_action(const QTable& q, int state, core::Random& random);

// With probability epsilon a uniformly random action, else greedy_action.
[[nodiscard]] int epsilon_greedy(const QTable& q, int state, double epsilon, core::Random& random);

[[nodiscard]] inline double max_value(const QTable& q, int state) { return q.row(state).maxCoeff(); }

}  // namespace cfq::learning
