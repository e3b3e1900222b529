// The M level of the paper (Section 4): low-resolution macro-states and the dense table m: S -> M.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "cfq/discretisation/free_space.hpp"
#include "cfq/discretisation/lattice.hpp"
#include "cfq/scenario/config.hpp"

namespace cfq::discretisation {

// A partition that cannot be built; the message says which cell or rectangle is at fault.
class PartitionError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// For macro-states derived from the map: "" when their count is near auto.target (within a factor of 1.5),
// else a sentence that says how far and why (the rooms are never merged across a doorway; C1-C3 cut
// further).
[[nodiscard]] std::string target_note(const scenario::MacroStatesConfig& config, int count);
// What to use where a hand-made partition breaks C1-C3 on a floor (`holds`: the M level's constraints):
// uniform blocks cut a real floor's rooms apart, and macro_states.auto derives them from the map; empty
// otherwise.
[[nodiscard]] std::string partition_advice(const scenario::MacroStatesConfig& config, bool holds);

class MacroStates {
 public:
  // uniform: blocks_x x blocks_y near-equal blocks of lattice columns and rows, boundaries at floor(i * n /
  // k); rects: world rectangles, a cell belongs to the one holding its centre (every free cell exactly once,
  // a wall
  //        cell at most once; an uncovered wall cell has no macro-state);
  // labels: one macro-state per grey level of an image spread over the bounds, numbered by ascending level;
  // automatic: derived from the map (auto_partition.hpp), cut along the bounding box of `goal_cells` where
  // they lie when auto.split_goal.
  static MacroStates build(const Lattice& lattice, const FreeSpace& free_space,
                           const scenario::MacroStatesConfig& config,
                           const std::vector<int>& goal_cells = {});
  // From an explicit table (-1 = none), for tests.
  explicit MacroStates(std::vector<int> table);

  [[nodiscard]] int count() const { return count_; }
  // m(s), or -1 for a wall cell outside every macro-state.
  [[nodiscard]] int of(int cell) const { return table_[cell]; }
  [[nodiscard]] const std::vector<int>& table() const { return table_; }
  [[nodiscard]] std::vector<std::vector<int>> cells_of_each() const;

 private:
  std::vector<int> table_;
  int count_ = 0;
};

}  // namespace cfq::discretisation
