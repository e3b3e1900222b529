#include "cfq/discretisation/room_segmentation.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>

#include "cfq/discretisation/constraints.hpp"
#include "cfq/discretisation/macro_states.hpp"
#include "cfq/discretisation/partition_repair.hpp"
#include "cfq/discretisation/piece_cuts.hpp"
#include "cfq/discretisation/room_cores.hpp"

namespace cfq::discretisation {

namespace {

// Pieces merged into a neighbour must leave the union filling this share of its convex hull at least.
constexpr double min_solidity = 0.75;
// Pieces under this fraction of a share are merged into a neighbour where the union stays convex.
constexpr double sliver_share = 0.2;
// C1/C3 repair rounds, and the growth past the target they may reach.
constexpr int max_repair_rounds = 24;
constexpr double max_growth = 4.0;

std::vector<int> table_of(const Lattice& lattice, const std::vector<Piece>& pieces) {
  std::vector<int> table(lattice.num_cells(), -1);
  for (int m = 0; m < static_cast<int>(pieces.size()); ++m) {
    for (const int c : pieces[m]) table[c] = m;
  }
  return table;
}

// True when no free cell of another piece lies inside the convex hull of `piece` (C1 for one piece).
bool convex_among(const Lattice& lattice, const std::vector<int>& table, const Piece& piece, int self) {
  std::vector<Vec2> centres;
  centres.reserve(piece.size());
  for (const int c : piece) centres.push_back(lattice.centre(c));
  const Polygon hull = scenario::convex_hull(std::move(centres));
  if (hull.vertices.size() < 3) return true;
  const CellBox box = bounding_box(lattice, piece);
  const double margin = convexity_margin * lattice.step_length();
  for (int row = std::max(0, box.row_min - 1); row <= std::min(lattice.rows() - 1, box.row_max + 1); ++row) {
    for (int col = std::max(0, box.col_min - 1); col <= std::min(lattice.cols() - 1, box.col_max + 1);
         ++col) {
      const int cell = lattice.index(col, row);
      const int m = table[cell];
      if (m < 0 || m == self) continue;
      if (std::binary_search(piece.begin(), piece.end(), cell)) continue;
      if (scenario::strictly_inside_convex(hull, lattice.centre(cell), margin)) return false;
    }
  }
  return true;
}

// Merges each piece under a fifth of a share into the neighbour it shares the most moves with, when the union
// is convex (C1), fills its hull well and has no more neighbours than actions; C3 is checked by the repair.
void merge_slivers(const Lattice& lattice, const FreeSpace& free_space, PieceCutter& cutter,
                   std::vector<Piece>& pieces) {
  std::vector<int> table = table_of(lattice, pieces);
  std::vector<char> gone(pieces.size(), 0);
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (gone[i] || static_cast<double>(pieces[i].size()) >= sliver_share * cutter.share()) continue;
    std::vector<std::pair<int, int>> shared;  // (moves, neighbour)
    for (const int c : pieces[i]) {
      for (int a = 0; a < free_space.num_actions(); ++a) {
        const int next = free_space.move_target(c, a);
        if (next < 0 || table[next] == static_cast<int>(i)) continue;
        auto it = std::find_if(shared.begin(), shared.end(),
                               [&](const auto& p) { return p.second == table[next]; });
        if (it == shared.end()) {
          shared.emplace_back(1, table[next]);
        } else {
          ++it->first;
        }
      }
    }
    std::sort(shared.begin(), shared.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    for (const auto& [moves, j] : shared) {
      Piece joined = pieces[i];
      joined.insert(joined.end(), pieces[j].begin(), pieces[j].end());
      std::sort(joined.begin(), joined.end());
      if (cutter.solidity(joined) < min_solidity) continue;
      if (!convex_among(lattice, table, joined, j)) continue;
      // The union's neighbours.
      std::vector<int> neighbours;
      for (const int c : joined) {
        for (int a = 0; a < free_space.num_actions(); ++a) {
          const int next = free_space.move_target(c, a);
          if (next < 0) continue;
          const int m = table[next];
          if (m == j || m == static_cast<int>(i)) continue;
          if (std::find(neighbours.begin(), neighbours.end(), m) == neighbours.end()) neighbours.push_back(m);
        }
      }
      if (static_cast<int>(neighbours.size()) > free_space.num_actions()) continue;
      for (const int c : pieces[i]) table[c] = j;
      pieces[j] = std::move(joined);
      pieces[i].clear();
      gone[i] = 1;
      break;
    }
  }
  pieces.erase(std::remove_if(pieces.begin(), pieces.end(), [](const Piece& p) { return p.empty(); }),
               pieces.end());
}

// The goal's piece cut along the lines of the goal's bounding box (both ways, or columns or rows only), so
// that from each part one direction leads to the goal.
std::vector<Piece> split_at_goal(const Lattice& lattice, PieceCutter& cutter,
                                 const std::vector<Piece>& pieces, const std::vector<int>& goal_cells,
                                 GoalCut cut) {
  const CellBox goal = bounding_box(lattice, goal_cells);
  const int c0 = goal.col_min, c1 = goal.col_max, r0 = goal.row_min, r1 = goal.row_max;
  const bool by_cols = cuts_columns(cut);
  const bool by_rows = cuts_rows(cut);
  std::vector<Piece> out;
  for (const Piece& piece : pieces) {
    const bool holds_goal = std::any_of(piece.begin(), piece.end(), [&](int c) {
      return std::binary_search(goal_cells.begin(), goal_cells.end(), c);
    });
    if (!holds_goal) {
      out.push_back(piece);
      continue;
    }
    std::array<Piece, 9> parts;
    for (const int c : piece) {
      const int col = lattice.col_of(c);
      const int row = lattice.row_of(c);
      const int x = by_cols ? (col < c0 ? 0 : col > c1 ? 2 : 1) : 1;
      const int y = by_rows ? (row < r0 ? 0 : row > r1 ? 2 : 1) : 1;
      parts[y * 3 + x].push_back(c);
    }
    for (const Piece& part : parts) {
      for (Piece& component : cutter.components(part)) out.push_back(std::move(component));
    }
  }
  return out;
}

// Macro-states numbered by their lowest cell, so the numbering does not depend on the order of the cuts.
void number_in_reading_order(std::vector<Piece>& pieces) {
  std::sort(pieces.begin(), pieces.end(),
            [](const Piece& a, const Piece& b) { return a.front() < b.front(); });
}

}  // namespace

std::vector<int> distance_partition(const Lattice& lattice, const FreeSpace& free_space, int target,
                                    const std::vector<int>& goal_cells) {
  check_partition_target(free_space, target);
  // Stage 1, the rooms (room_cores); stage 2, their pieces (piece_cuts); stage 3, the repairs.
  PieceComponents components(free_space);
  const std::vector<Piece> rooms = find_rooms(lattice, free_space, components);
  PieceCutter cutter(lattice, free_space, static_cast<double>(free_space.free_count()) / target);
  // No patience: every round may add violations, the best partition seen is kept.
  const RepairLimits limits{
      max_repair_rounds, max_repair_rounds,
      static_cast<std::size_t>(max_growth * std::max<double>(target, rooms.size())) + 8};
  const auto table = [&](const std::vector<Piece>& pieces) { return table_of(lattice, pieces); };
  const auto cut = [&](const Piece& piece, bool not_convex) {
    return cutter.cut(piece, not_convex ? PieceCutter::Aim::convexity : PieceCutter::Aim::halve);
  };
  const auto finish = [&](std::vector<Piece> pieces) {
    pieces = cutter.cut_to(cutter.cut_all(pieces), target);
    merge_slivers(lattice, free_space, cutter, pieces);
    repair_partition(lattice, free_space, limits, table, cut, pieces);
    // The repair's cuts leave small pieces: merged back where C1-C3 allow, then repaired once more.
    merge_slivers(lattice, free_space, cutter, pieces);
    repair_partition(lattice, free_space, limits, table, cut, pieces);
    return pieces;
  };
  const std::vector<Piece> cut_rooms = cutter.cut_all(rooms);
  std::vector<Piece> pieces = finish(cut_rooms);
  if (!goal_cells.empty()) {
    std::vector<int> goal = goal_cells;
    std::sort(goal.begin(), goal.end());
    pieces = with_goal_cuts(
        std::move(pieces),
        [&](GoalCut way) { return finish(split_at_goal(lattice, cutter, cut_rooms, goal, way)); },
        [&](const std::vector<Piece>& candidate) {
          return violating_macro_states(lattice, free_space, table_of(lattice, candidate)).empty();
        });
  }
  number_in_reading_order(pieces);
  return table_of(lattice, pieces);
}

}  // namespace cfq::discretisation
