#include "cfq/discretisation/auto_partition.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <string>

#include "cfq/discretisation/constraints.hpp"
#include "cfq/discretisation/macro_states.hpp"
#include "cfq/discretisation/partition_repair.hpp"

namespace cfq::discretisation {

namespace {

// The weights of a cut's score (lower is better): the fraction of the cut line that is open, the imbalance
// of the two sides' free cells, and a penalty for cutting a block across its short side. Measured on the
// shipped maps and docs/maps.md's, they put cuts on walls and doorways first and cut open rooms into halves.
constexpr double imbalance_weight = 0.6;
constexpr double aspect_weight = 0.4;
// A block may hold up to this many times the share of one macro-state before it must be cut.
constexpr double size_tolerance = 1.5;
// A wall crossing a block, open on at most this fraction of the line, separates two rooms, ...
constexpr double room_opening = 0.4;
// ... when each side holds at least this fraction of a macro-state's share.
constexpr double room_min_share = 0.25;
// Leaves smaller than this fraction of the share are merged into a neighbour where the union is a rectangle.
constexpr double sliver_share = 0.2;
// A block longer than this many times its width is cut across (a corridor into segments, so that a robot
// entering it from a side door gets to choose again soon).
constexpr double max_aspect = 2.0;
// C3 repair rounds before giving up (each cuts every violating block once), and how far past the target
// the repair may grow the partition.
constexpr int max_repair_rounds = 32;
constexpr double max_growth = 4.0;
constexpr int repair_patience = 3;  // rounds that may add violations before the repair gives up

struct Block {
  int c0 = 0;
  int c1 = -1;
  int r0 = 0;
  int r1 = -1;

  [[nodiscard]] bool empty() const { return c0 > c1 || r0 > r1; }
  [[nodiscard]] int width() const { return c1 - c0 + 1; }
  [[nodiscard]] int height() const { return r1 - r0 + 1; }
  [[nodiscard]] bool holds(int col, int row) const {
    return col >= c0 && col <= c1 && row >= r0 && row <= r1;
  }
};

struct Cut {
  bool vertical = true;  // a vertical line between columns at-1 and at (else between rows at-1 and at)
  int at = 0;
  double score = std::numeric_limits<double>::infinity();
  double open_fraction = 1.0;
  long long smaller_side = 0;
};

class Partitioner {
 public:
  Partitioner(const Lattice& lattice, const FreeSpace& free_space, int target)
      : lattice_(lattice), free_space_(free_space), cover_(free_space.mask()) {
    share_ = static_cast<double>(free_space.free_count()) / target;
    min_side_ = lattice.kind() == LatticeKind::hex6 ? 3 : 2;
  }

  [[nodiscard]] std::vector<Block> partition() const {
    return cut_while(shrink({0, lattice_.cols() - 1, 0, lattice_.rows() - 1}),
                     [this](const Block& b) { return cut_needed(b); });
  }

  // Cuts a block in two at its best line regardless of its size (C3 repair), each half then until its free
  // cells are connected; the block itself when it is a single cell.
  [[nodiscard]] std::vector<Block> split(const Block& block) const {
    const std::optional<Cut> cut = best_cut(block, false);
    if (!cut) return {block};
    const auto [a, b] = halves(block, *cut);
    std::vector<Block> parts = separate(shrink(a));
    for (const Block& piece : separate(shrink(b))) parts.push_back(piece);
    return parts;
  }

  // A block cut until each piece's free cells are connected.
  [[nodiscard]] std::vector<Block> separate(const Block& block) const {
    return cut_while(block, [this](const Block& b) {
      return components(b) > 1 ? best_cut(b, false) : std::optional<Cut>();
    });
  }

  [[nodiscard]] long long covered_count(const Block& b) const {
    long long n = 0;
    for (int row = b.r0; row <= b.r1; ++row) {
      for (int col = b.c0; col <= b.c1; ++col) n += covered(col, row);
    }
    return n;
  }

  [[nodiscard]] int components(const Block& b) const {
    std::vector<char> seen(static_cast<std::size_t>(b.width()) * b.height(), 0);
    const auto local = [&](int cell) {
      return static_cast<std::size_t>(lattice_.row_of(cell) - b.r0) * b.width() +
             (lattice_.col_of(cell) - b.c0);
    };
    int count = 0;
    std::vector<int> stack;
    for (int row = b.r0; row <= b.r1; ++row) {
      for (int col = b.c0; col <= b.c1; ++col) {
        const int start = lattice_.index(col, row);
        if (!covered(col, row) || seen[local(start)]) continue;
        ++count;
        seen[local(start)] = 1;
        stack.push_back(start);
        while (!stack.empty()) {
          const int cell = stack.back();
          stack.pop_back();
          for (int a = 0; a < free_space_.num_actions(); ++a) {
            const int next = free_space_.move_target(cell, a);
            if (next < 0 || !cover_[next] || !b.holds(lattice_.col_of(next), lattice_.row_of(next))) continue;
            if (seen[local(next)]) continue;
            seen[local(next)] = 1;
            stack.push_back(next);
          }
        }
      }
    }
    return count;
  }

  [[nodiscard]] double share() const { return share_; }

  // The tightest block around the covered cells of `b` (empty when none).
  [[nodiscard]] Block shrink(const Block& b) const {
    Block out{b.c1 + 1, b.c0 - 1, b.r1 + 1, b.r0 - 1};
    for (int row = b.r0; row <= b.r1; ++row) {
      for (int col = b.c0; col <= b.c1; ++col) {
        if (!covered(col, row)) continue;
        out.c0 = std::min(out.c0, col);
        out.c1 = std::max(out.c1, col);
        out.r0 = std::min(out.r0, row);
        out.r1 = std::max(out.r1, row);
      }
    }
    if (out.c0 > out.c1) return Block{0, -1, 0, -1};
    return out;
  }

 private:
  [[nodiscard]] int covered(int col, int row) const { return cover_[lattice_.index(col, row)]; }

  // Cuts `start` and its pieces, depth first, while `needs_cut` names a cut; the pieces it no longer cuts.
  template <typename NeedsCut>
  [[nodiscard]] std::vector<Block> cut_while(const Block& start, NeedsCut needs_cut) const {
    std::vector<Block> pending{start};
    std::vector<Block> leaves;
    while (!pending.empty()) {
      const Block block = pending.back();
      pending.pop_back();
      if (block.empty()) continue;
      const std::optional<Cut> cut = needs_cut(block);
      if (!cut) {
        leaves.push_back(block);
        continue;
      }
      const auto [a, b] = halves(block, *cut);
      pending.push_back(shrink(b));
      pending.push_back(shrink(a));
    }
    return leaves;
  }

  [[nodiscard]] static std::pair<Block, Block> halves(const Block& b, const Cut& cut) {
    if (cut.vertical) return {{b.c0, cut.at - 1, b.r0, b.r1}, {cut.at, b.c1, b.r0, b.r1}};
    return {{b.c0, b.c1, b.r0, cut.at - 1}, {b.c0, b.c1, cut.at, b.r1}};
  }

  // The cut a block needs, or none when it is a leaf.
  [[nodiscard]] std::optional<Cut> cut_needed(const Block& b) const {
    const long long free = covered_count(b);
    if (components(b) > 1 || static_cast<double>(free) > size_tolerance * share_) return best_cut(b, true);
    const double aspect =
        static_cast<double>(std::max(b.width(), b.height())) / std::min(b.width(), b.height());
    if (aspect > max_aspect && static_cast<double>(free) > room_min_share * share_) return best_cut(b, true);
    // Two rooms joined by a doorway are two macro-states even when small enough together.
    const std::optional<Cut> cut = best_cut(b, true);
    if (cut && cut->open_fraction <= room_opening &&
        static_cast<double>(cut->smaller_side) >= room_min_share * share_) {
      return cut;
    }
    return std::nullopt;
  }

  // The lowest-scoring line across the block; with `keep_sides`, a line that is not closed must leave each
  // side min_side_ cells wide (no slivers along an open line).
  [[nodiscard]] std::optional<Cut> best_cut(const Block& b, bool keep_sides) const {
    const int w = b.width();
    const int h = b.height();
    // Free cells per column and per row, and for each line the cells with a move across it.
    std::vector<long long> per_col(w, 0);
    std::vector<long long> per_row(h, 0);
    std::vector<long long> open_col(w + 1, 0);  // open_col[x]: cells of column x-1 with a move into column x
    std::vector<long long> open_row(h + 1, 0);
    for (int row = b.r0; row <= b.r1; ++row) {
      for (int col = b.c0; col <= b.c1; ++col) {
        if (!covered(col, row)) continue;
        ++per_col[col - b.c0];
        ++per_row[row - b.r0];
        const int cell = lattice_.index(col, row);
        bool right = false;
        bool up = false;
        for (int a = 0; a < free_space_.num_actions(); ++a) {
          const int next = free_space_.move_target(cell, a);
          if (next < 0 || !cover_[next]) continue;
          const int nc = lattice_.col_of(next);
          const int nr = lattice_.row_of(next);
          if (!b.holds(nc, nr)) continue;
          right = right || nc > col;
          up = up || nr > row;
        }
        if (right) ++open_col[col - b.c0 + 1];
        if (up) ++open_row[row - b.r0 + 1];
      }
    }
    const long long total = std::accumulate(per_col.begin(), per_col.end(), 0LL);
    std::optional<Cut> best;
    const auto consider = [&](bool vertical, const std::vector<long long>& per,
                              const std::vector<long long>& open, int length, int across) {
      long long before = 0;
      for (int x = 1; x < length; ++x) {
        before += per[x - 1];
        const long long after = total - before;
        if (before == 0 || after == 0) continue;
        const bool closed = open[x] == 0;
        if (keep_sides && !closed && (x < min_side_ || length - x < min_side_)) continue;
        Cut cut;
        cut.vertical = vertical;
        cut.at = (vertical ? b.c0 : b.r0) + x;
        cut.open_fraction = static_cast<double>(open[x]) / across;
        cut.smaller_side = std::min(before, after);
        const double imbalance = static_cast<double>(std::abs(before - after)) / total;
        // Cutting along the long side makes two long thin blocks: penalise a cut by the share of the block's
        // extent that lies along it.
        const double aspect = static_cast<double>(across) / (across + length);
        cut.score = cut.open_fraction + imbalance_weight * imbalance + aspect_weight * aspect;
        if (!best || cut.score < best->score) best = cut;
      }
    };
    consider(true, per_col, open_col, w, h);
    consider(false, per_row, open_row, h, w);
    return best;
  }

  const Lattice& lattice_;
  const FreeSpace& free_space_;
  const std::vector<std::uint8_t>& cover_;
  double share_ = 1.0;
  int min_side_ = 2;
};

// Every cell of a block's rectangle belongs to it, walls too, so that it stays convex (C1); cells outside
// every block are walls and belong to none.
std::vector<int> table_of(const Lattice& lattice, const std::vector<Block>& blocks) {
  std::vector<int> table(lattice.num_cells(), -1);
  for (int m = 0; m < static_cast<int>(blocks.size()); ++m) {
    const Block& b = blocks[m];
    for (int row = b.r0; row <= b.r1; ++row) {
      for (int col = b.c0; col <= b.c1; ++col) table[lattice.index(col, row)] = m;
    }
  }
  return table;
}

// Two blocks whose union is a rectangle: they share a whole side.
std::optional<Block> union_rectangle(const Block& a, const Block& b) {
  if (a.r0 == b.r0 && a.r1 == b.r1 && (a.c1 + 1 == b.c0 || b.c1 + 1 == a.c0))
    return Block{std::min(a.c0, b.c0), std::max(a.c1, b.c1), a.r0, a.r1};
  if (a.c0 == b.c0 && a.c1 == b.c1 && (a.r1 + 1 == b.r0 || b.r1 + 1 == a.r0))
    return Block{a.c0, a.c1, std::min(a.r0, b.r0), std::max(a.r1, b.r1)};
  return std::nullopt;
}

// C1-C3 on the blocks' table (C2 too: a merge must not break it).
bool holds_c1_c3(const Lattice& lattice, const FreeSpace& free_space, const std::vector<Block>& blocks) {
  return check_macro_level(lattice, free_space, MacroStates(table_of(lattice, blocks))).all_hold();
}

// Merges each sliver into a neighbour it forms a rectangle with, when the union keeps C1-C3.
void merge_slivers(const Lattice& lattice, const FreeSpace& free_space, const Partitioner& partitioner,
                   std::vector<Block>& blocks) {
  bool merged = true;
  while (merged) {
    merged = false;
    for (std::size_t i = 0; i < blocks.size() && !merged; ++i) {
      if (static_cast<double>(partitioner.covered_count(blocks[i])) >= sliver_share * partitioner.share())
        continue;
      for (std::size_t j = 0; j < blocks.size() && !merged; ++j) {
        if (i == j) continue;
        const std::optional<Block> joined = union_rectangle(blocks[i], blocks[j]);
        if (!joined || partitioner.components(*joined) != 1) continue;
        std::vector<Block> trial = blocks;
        trial[j] = *joined;
        trial.erase(trial.begin() + static_cast<std::ptrdiff_t>(i));
        if (!holds_c1_c3(lattice, free_space, trial)) continue;
        blocks = std::move(trial);
        merged = true;
      }
    }
  }
}

// Macro-states numbered row-major by their lower-left corner, so the numbering does not depend on the order
// in which blocks were cut.
void number_in_reading_order(std::vector<Block>& blocks) {
  std::sort(blocks.begin(), blocks.end(),
            [](const Block& a, const Block& b) { return a.r0 != b.r0 ? a.r0 < b.r0 : a.c0 < b.c0; });
}

// Cuts each block that holds goal cells along the lines of the goal's bounding box (up to nine pieces, each
// then cut until its free cells are connected): from each piece one direction leads to the goal, where a
// single macro action over the whole block would pass it by.

std::vector<Block> split_at_goal(const Lattice& lattice, const Partitioner& partitioner,
                                 const std::vector<Block>& blocks, const std::vector<int>& goal_cells,
                                 GoalCut cut) {
  if (goal_cells.empty()) return blocks;
  const CellBox box = bounding_box(lattice, goal_cells);
  const Block goal{box.col_min, box.col_max, box.row_min, box.row_max};
  const auto holds_goal = [&](const Block& b) {
    return std::any_of(goal_cells.begin(), goal_cells.end(),
                       [&](int cell) { return b.holds(lattice.col_of(cell), lattice.row_of(cell)); });
  };
  std::vector<Block> out;
  for (const Block& b : blocks) {
    if (!holds_goal(b)) {
      out.push_back(b);
      continue;
    }
    const int big = std::max(lattice.cols(), lattice.rows());
    const bool by_cols = cuts_columns(cut);
    const bool by_rows = cuts_rows(cut);
    const std::array<std::pair<int, int>, 3> cols =
        by_cols ? std::array<std::pair<int, int>, 3>{{{b.c0, goal.c0 - 1},
                                                      {goal.c0, goal.c1},
                                                      {goal.c1 + 1, b.c1}}}
                : std::array<std::pair<int, int>, 3>{{{b.c0, b.c1}, {big, -1}, {big, -1}}};
    const std::array<std::pair<int, int>, 3> rows =
        by_rows ? std::array<std::pair<int, int>, 3>{{{b.r0, goal.r0 - 1},
                                                      {goal.r0, goal.r1},
                                                      {goal.r1 + 1, b.r1}}}
                : std::array<std::pair<int, int>, 3>{{{b.r0, b.r1}, {big, -1}, {big, -1}}};
    for (const auto& [r0, r1] : rows) {
      for (const auto& [c0, c1] : cols) {
        const Block piece{std::max(c0, b.c0), std::min(c1, b.c1), std::max(r0, b.r0), std::min(r1, b.r1)};
        if (piece.empty()) continue;
        for (const Block& part : partitioner.separate(partitioner.shrink(piece))) out.push_back(part);
      }
    }
  }
  return out;
}

}  // namespace

std::vector<int> rooms_partition(const Lattice& lattice, const FreeSpace& free_space, int target,
                                 const std::vector<int>& goal_cells) {
  check_partition_target(free_space, target);
  const Partitioner partitioner(lattice, free_space, target);
  const std::vector<Block> rooms = partitioner.partition();
  const RepairLimits limits{max_repair_rounds, repair_patience,
                            static_cast<std::size_t>(max_growth * target) + 8};
  const auto table = [&](const std::vector<Block>& blocks) { return table_of(lattice, blocks); };
  const auto split = [&](const Block& block, bool /*not_convex: a rectangle is convex*/) {
    return partitioner.split(block);
  };
  const auto finish = [&](std::vector<Block> blocks) {
    repair_partition(lattice, free_space, limits, table, split, blocks);
    merge_slivers(lattice, free_space, partitioner, blocks);
    return blocks;
  };
  std::vector<Block> blocks = finish(rooms);
  if (!goal_cells.empty()) {
    blocks = with_goal_cuts(
        std::move(blocks),
        [&](GoalCut cut) { return finish(split_at_goal(lattice, partitioner, rooms, goal_cells, cut)); },
        [&](const std::vector<Block>& candidate) { return holds_c1_c3(lattice, free_space, candidate); });
  }
  number_in_reading_order(blocks);
  return table_of(lattice, blocks);
}

}  // namespace cfq::discretisation
