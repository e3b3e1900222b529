// Dense action-value tables: row-major (states x actions) so that a state's row is contiguous and its max is
// cheap.
#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <string_view>

#include "cfq/core/random.hpp"

namespace cfq::learning {

using QTable = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using QRow = Eigen::Block<const QTable, 1, Eigen::Dynamic, true>;

// An action of maximal value, chosen uniformly among equal maxima (never "the first index": with a
// zero-initialised table that would send every agent along action 0).
[[nodiscard]] int greedy_action(const QTable& q, int state, core::Random& random);

// With probability epsilon a uniformly random action, else greedy_action.
[[nodiscard]] int epsilon_greedy(const QTable& q, int state, double epsilon, core::Random& random);

[[nodiscard]] inline double max_value(const QTable& q, int state) {
  return q.row(state).maxCoeff();
}

// A table as text: the line `cfq-table 1 KIND ROWS COLS`, then one line of values per row, 17 significant
// digits (a double reads back exactly). Written atomically.
void save_table(const QTable& table, std::string_view kind, const std::filesystem::path& file);
// Throws std::runtime_error when the file is unreadable, of another kind or of another shape.
[[nodiscard]] QTable load_table(std::string_view kind, Eigen::Index rows, Eigen::Index cols,
                                const std::filesystem::path& file);

}  // namespace cfq::learning
