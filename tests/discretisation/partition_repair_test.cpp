// The steps both map-derived partitioners share (partition_repair): the target's check, the violations of
// C1 and C3, the repair that cuts violating pieces, and G1's choice of the goal's cuts.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>

#include "cfq/discretisation/auto_partition.hpp"
#include "cfq/discretisation/constraints.hpp"
#include "cfq/discretisation/macro_states.hpp"
#include "cfq/discretisation/partition_repair.hpp"
#include "cfq/discretisation/room_segmentation.hpp"

using namespace cfq;
using namespace cfq::discretisation;

namespace {

// A 4 x 3 room of square8 cells, every cell free.
struct Room {
  Lattice lattice{LatticeKind::square8, scenario::Rect{0.0, 0.0, 4.0, 3.0}, 4, 3};
  FreeSpace free_space{lattice, std::vector<std::uint8_t>(12, 1)};
};

// Pieces as lists of columns, a piece holding every row of its columns; the table m(s) of a list of them.
using Columns = std::vector<int>;
std::vector<int> table_of(const Lattice& lattice, const std::vector<Columns>& pieces) {
  std::vector<int> table(lattice.num_cells(), -1);
  for (int m = 0; m < static_cast<int>(pieces.size()); ++m) {
    for (const int col : pieces[m]) {
      for (int row = 0; row < lattice.rows(); ++row) table[lattice.index(col, row)] = m;
    }
  }
  return table;
}

}  // namespace

TEST_CASE("the target must be between 1 and the free cells", "[macro][repair]") {
  const Room room;
  CHECK_THROWS_WITH(check_partition_target(room.free_space, 0), "auto.target must be at least 1");
  CHECK_THROWS_WITH(check_partition_target(room.free_space, 13), "auto.target 13 exceeds the 12 free cells");
  CHECK_NOTHROW(check_partition_target(room.free_space, 12));
}

TEST_CASE("a macro-state split in two by another violates C1 and is cut until C1 holds", "[macro][repair]") {
  const Room room;
  // Columns {0, 2} around column 1: m0's hull holds m1's cells (C1).
  const std::vector<Columns> split{{0, 2}, {1}, {3}};
  std::vector<int> not_convex;
  const std::vector<int> offending =
      violating_macro_states(room.lattice, room.free_space, table_of(room.lattice, split), &not_convex);
  CHECK(offending == std::vector<int>{0});
  CHECK(not_convex == std::vector<int>{0});
  CHECK(violating_macro_states(room.lattice, room.free_space, table_of(room.lattice, {{0, 1}, {2, 3}}))
            .empty());
  // The repair cuts the violating piece into its columns (the cut is told it is not convex) and stops.
  std::vector<Columns> pieces = split;
  int cuts = 0;
  const auto cut = [&](const Columns& piece, bool not_convex_piece) {
    ++cuts;
    CHECK(not_convex_piece);
    std::vector<Columns> parts;
    for (const int col : piece) parts.push_back({col});
    return parts;
  };
  const auto table = [&](const std::vector<Columns>& p) { return table_of(room.lattice, p); };
  repair_partition(room.lattice, room.free_space, RepairLimits{8, 8, 100}, table, cut, pieces);
  CHECK(cuts == 1);
  CHECK(pieces == std::vector<Columns>{{0}, {2}, {1}, {3}});
  CHECK(violating_macro_states(room.lattice, room.free_space, table(pieces)).empty());
}

TEST_CASE("a repair that cannot cut keeps the partition it was given", "[macro][repair]") {
  const Room room;
  std::vector<Columns> pieces{{0, 2}, {1}, {3}};
  const auto uncuttable = [](const Columns& piece, bool) { return std::vector<Columns>{piece}; };
  const auto table = [&](const std::vector<Columns>& p) { return table_of(room.lattice, p); };
  repair_partition(room.lattice, room.free_space, RepairLimits{8, 8, 100}, table, uncuttable, pieces);
  CHECK(pieces == std::vector<Columns>{{0, 2}, {1}, {3}});
}

TEST_CASE("G1 takes the first way of cutting at the goal that holds C1-C3", "[macro][repair]") {
  using Partition = std::string;
  std::vector<GoalCut> tried;
  const auto with_cut = [&](GoalCut way) {
    tried.push_back(way);
    return way == GoalCut::both ? Partition("both") : way == GoalCut::columns ? "columns" : "rows";
  };
  // Only the rows' cut holds: both other ways are tried first.
  CHECK(with_goal_cuts(Partition("none"), with_cut,
                       [](const Partition& p) { return p == "none" || p == "rows"; }) == "rows");
  CHECK(tried == std::vector<GoalCut>{GoalCut::both, GoalCut::columns, GoalCut::rows});
  // No cut holds and the partition without them does: no cut.
  CHECK(with_goal_cuts(Partition("none"), with_cut, [](const Partition& p) { return p == "none"; }) ==
        "none");
  // Nothing holds, not even the partition without cuts: the first way's, the cuts cost nothing there.
  CHECK(with_goal_cuts(Partition("none"), with_cut, [](const Partition&) { return false; }) == "both");
  CHECK(cuts_columns(GoalCut::both));
  CHECK(cuts_rows(GoalCut::both));
  CHECK_FALSE(cuts_rows(GoalCut::columns));
  CHECK_FALSE(cuts_columns(GoalCut::rows));
}

TEST_CASE("G1: both partitioners cut the goal's macro-state along the goal's bounding box",
          "[macro][repair]") {
  // An open 10 m x 10 m room at 0.5 m cells, target 9, a 3 m goal square in its middle (columns and rows
  // 7-12). Without G1 the macro-states that hold goal cells hold others too; with it, each holds goal cells
  // only, so that from each of their neighbours one direction leads to the goal.
  const Lattice lattice(LatticeKind::square8, scenario::Rect{0.0, 0.0, 10.0, 10.0}, 20, 20);
  const FreeSpace free_space(lattice, std::vector<std::uint8_t>(lattice.num_cells(), 1));
  std::vector<int> goal;
  std::vector<char> is_goal(lattice.num_cells(), 0);
  for (int row = 7; row <= 12; ++row) {
    for (int col = 7; col <= 12; ++col) {
      goal.push_back(lattice.index(col, row));
      is_goal[goal.back()] = 1;
    }
  }
  // The cells outside the goal in macro-states that hold goal cells.
  const auto strays = [&](const MacroStates& macro) {
    int count = 0;
    for (int cell = 0; cell < lattice.num_cells(); ++cell) {
      if (is_goal[cell]) continue;
      const int m = macro.of(cell);
      count += std::any_of(goal.begin(), goal.end(), [&](int g) { return macro.of(g) == m; }) ? 1 : 0;
    }
    return count;
  };
  using Partition =
      std::function<std::vector<int>(const Lattice&, const FreeSpace&, int, const std::vector<int>&)>;
  for (const auto& [method, partition] :
       {std::pair<std::string, Partition>{"rooms", rooms_partition},
        std::pair<std::string, Partition>{"distance", distance_partition}}) {
    INFO("method " << method);
    CHECK(strays(MacroStates(partition(lattice, free_space, 9, {}))) > 0);
    const MacroStates macro(partition(lattice, free_space, 9, goal));
    CHECK(strays(macro) == 0);
    CHECK(check_macro_level(lattice, free_space, macro).all_hold());
  }
}
