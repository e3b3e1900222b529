// What both map-derived partitioners do once they have cut the free space (macro_states.auto; the rooms
// method's rectangles, auto_partition, and the distance method's pieces, room_segmentation): the target
// checked, the macro-states that violate C1 or C3 (Section 2.2) found on a candidate table, the violating
// pieces cut again until the checker passes (keeping the best partition seen), the goal's piece cut along the
// goal's bounding box as far as C1-C3 allow (Reading G1), and the macro-states numbered in reading order.
// A partitioner brings its own piece type and its own cuts; the steps here are the same for both.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include "cfq/discretisation/free_space.hpp"
#include "cfq/discretisation/lattice.hpp"

namespace cfq::discretisation {

// Throws PartitionError unless 1 <= target <= the free cells.
void check_partition_target(const FreeSpace& free_space, int target);

// The macro-states of the table m(s) that violate C1 or C3, ascending and distinct (empty: both hold);
// `not_convex` gets those that violate C1.
[[nodiscard]] std::vector<int> violating_macro_states(const Lattice& lattice, const FreeSpace& free_space,
                                                      std::vector<int> table,
                                                      std::vector<int>* not_convex = nullptr);

struct RepairLimits {
  int rounds = 0;              // each cuts every violating piece once
  int patience = 0;            // rounds in a row that may not lower the violations before it gives up
  std::size_t max_pieces = 0;  // the partition may grow this far
};

// Cuts every piece that violates C1 or C3 until the partition holds them. Cutting can also add violations (a
// lattice of 4 actions admits few neighbours): it stops when the partition has grown past the limit, when no
// piece can be cut further or when `patience` rounds have not lowered the count, and keeps the partition with
// the fewest violations seen. table_of(pieces) is the partition's table m(s); cut(piece, not_convex) its
// parts (the piece itself when it cannot be cut), not_convex when the piece violates C1.
template <class Piece, class TableOf, class Cut>
void repair_partition(const Lattice& lattice, const FreeSpace& free_space, const RepairLimits& limits,
                      const TableOf& table_of, const Cut& cut, std::vector<Piece>& pieces) {
  std::vector<Piece> best = pieces;
  std::size_t best_count = std::numeric_limits<std::size_t>::max();
  int rounds_without_progress = 0;
  for (int round = 0; round < limits.rounds; ++round) {
    std::vector<int> not_convex;
    const std::vector<int> offending =
        violating_macro_states(lattice, free_space, table_of(pieces), &not_convex);
    if (offending.empty()) return;
    if (offending.size() < best_count) {
      best_count = offending.size();
      best = pieces;
      rounds_without_progress = 0;
    } else if (++rounds_without_progress > limits.patience) {
      break;
    }
    if (pieces.size() > limits.max_pieces) break;
    std::vector<Piece> next;
    for (int m = 0; m < static_cast<int>(pieces.size()); ++m) {
      if (!std::binary_search(offending.begin(), offending.end(), m)) {
        next.push_back(std::move(pieces[m]));
        continue;
      }
      const bool convexity = std::binary_search(not_convex.begin(), not_convex.end(), m);
      for (Piece& part : cut(pieces[m], convexity)) next.push_back(std::move(part));
    }
    // `next` holds every piece now (those of `pieces` were moved into it), cut or not.
    const bool stuck = next.size() == pieces.size();  // nothing could be cut further
    pieces = std::move(next);
    if (stuck) break;
  }
  if (violating_macro_states(lattice, free_space, table_of(pieces)).size() >= best_count)
    pieces = std::move(best);
}

// How the goal's piece is cut along the goal's bounding box (G1): both ways, along its columns only, or its
// rows only; tried in this order.
enum class GoalCut { both, columns, rows };
inline constexpr std::array<GoalCut, 3> goal_cuts{GoalCut::both, GoalCut::columns, GoalCut::rows};
[[nodiscard]] inline bool cuts_columns(GoalCut cut) {
  return cut != GoalCut::rows;
}
[[nodiscard]] inline bool cuts_rows(GoalCut cut) {
  return cut != GoalCut::columns;
}

// G1's choice: the partition of the first way of cutting whose partition `holds` C1-C3 (with_cut(way) builds
// it, repaired); the partition without the goal's cuts when none holds, unless that one does not hold either
// (then the first way's: the goal's cuts cost nothing there).
template <class Partition, class WithCut, class Holds>
[[nodiscard]] Partition with_goal_cuts(Partition without, const WithCut& with_cut, const Holds& holds) {
  const bool without_holds = holds(without);
  for (const GoalCut way : goal_cuts) {
    Partition split = with_cut(way);
    if (holds(split) || !without_holds) return split;
  }
  return without;
}

}  // namespace cfq::discretisation
