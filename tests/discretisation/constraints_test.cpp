#include <catch2/catch.hpp>

#include "cfq/experiment/spaces.hpp"
#include "cfq/learning/make_agent.hpp"
#include "cfq/world/layout.hpp"

#include "cfq/discretisation/constraints.hpp"
#include "cfq/discretisation/free_space.hpp"
#include "cfq/discretisation/lattice.hpp"
#include "cfq/discretisation/macro_states.hpp"
#include "cfq/experiment/load.hpp"
#include "cfq/scenario/loader.hpp"
#include "support/shipped_scenarios.hpp"
#include "support/temp_dir.hpp"

#include <fstream>
#include <iterator>

using namespace cfq::discretisation;
using cfq::scenario::LatticeKind;
using cfq::scenario::Rect;

namespace {

const Rect bounds{0.0, 0.0, 6.0, 6.0};

std::vector<int> blocks(const Lattice& lattice, int width, int height) {
  std::vector<int> table(lattice.num_cells());
  const int per_row = lattice.cols() / width;
  for (int c = 0; c < lattice.num_cells(); ++c) {
    table[c] = (lattice.row_of(c) / height) * per_row + lattice.col_of(c) / width;
  }
  return table;
}

}  // namespace

TEST_CASE("an open uniform partition satisfies all three constraints", "[constraints]") {
  const Lattice lattice(LatticeKind::square8, bounds, 6, 6);
  const FreeSpace free_space(lattice, std::vector<std::uint8_t>(36, 1));
  const ConstraintReport report = check_constraints(lattice, free_space, MacroStates(blocks(lattice, 2, 2)));
  CHECK(report.all_hold());
  CHECK(report.s.max_neighbours == 8);
  CHECK(report.m.max_neighbours == 8);  // the centre block touches all eight others
  CHECK(report.m.states == 9);
}

TEST_CASE("an L-shaped macro-state violates C1", "[constraints]") {
  const Lattice lattice(LatticeKind::square8, bounds, 6, 6);
  const FreeSpace free_space(lattice, std::vector<std::uint8_t>(36, 1));
  std::vector<int> table(36, 1);
  // m0: the bottom row plus the left column: an L.
  for (int c = 0; c < 36; ++c) {
    if (lattice.row_of(c) == 0 || lattice.col_of(c) == 0) table[c] = 0;
  }
  const ConstraintReport report = check_constraints(lattice, free_space, MacroStates(table));
  CHECK_FALSE(report.m.c1.holds);
  REQUIRE_FALSE(report.m.c1.offenders.empty());
  CHECK_THAT(report.m.c1.offenders.front(), Catch::StartsWith("m0: ") && Catch::Contains("not convex"));
  CHECK(report.s.all_hold());
}

TEST_CASE("C1 holds for macro-states that are convex but not rectangles: a floor cut along a diagonal",
          "[constraints]") {
  // Two triangles of a 12 x 12 floor, the cut along col + row = 11 (a wall at 45 degrees in a rotated
  // building): each is convex, neither is a rectangle of cells.
  const Lattice lattice(LatticeKind::square8, bounds, 12, 12);
  const FreeSpace free_space(lattice, std::vector<std::uint8_t>(144, 1));
  std::vector<int> table(144);
  for (int c = 0; c < 144; ++c) table[c] = lattice.col_of(c) + lattice.row_of(c) < 12 ? 0 : 1;
  CHECK(check_constraints(lattice, free_space, MacroStates(table)).m.c1.holds);
  // One cell of the lower triangle given to the upper one makes it reach inside the lower's hull.
  table[lattice.index(3, 3)] = 1;
  const ConstraintReport report = check_constraints(lattice, free_space, MacroStates(table));
  CHECK_FALSE(report.m.c1.holds);
}

TEST_CASE("C1: walls inside the hull of a macro-state are no states, an L of free cells round a wall holds",
          "[constraints]") {
  // The L of the test above, with the other cells walls: no state of another macro-state lies in its hull.
  const Lattice lattice(LatticeKind::square8, bounds, 6, 6);
  std::vector<std::uint8_t> free(36, 0);
  for (int c = 0; c < 36; ++c) free[c] = lattice.row_of(c) == 0 || lattice.col_of(c) == 0 ? 1 : 0;
  const FreeSpace free_space(lattice, free);
  std::vector<int> table(36, -1);
  for (int c = 0; c < 36; ++c) table[c] = free[c] != 0 ? 0 : -1;
  CHECK(check_constraints(lattice, free_space, MacroStates(table)).m.c1.holds);
}

TEST_CASE("a macro-state split by a wall violates C1", "[constraints]") {
  const Lattice lattice(LatticeKind::square8, bounds, 6, 6);
  std::vector<std::uint8_t> free(36, 1);
  for (int row = 0; row < 6; ++row) free[lattice.index(1, row)] = 0;  // a wall along column 1
  const FreeSpace free_space(lattice, free);
  std::vector<int> table(36, 0);
  for (int c = 0; c < 36; ++c) table[c] = lattice.col_of(c) < 3 ? 0 : 1;
  const ConstraintReport report = check_constraints(lattice, free_space, MacroStates(table));
  CHECK_FALSE(report.m.c1.holds);
  CHECK_THAT(report.m.c1.offenders.front(), Catch::Contains("split into 2 parts"));
}

TEST_CASE("a diagonal past a wall corner does not connect a macro-state", "[constraints]") {
  const Lattice lattice(LatticeKind::square8, Rect{0, 0, 2, 2}, 2, 2);
  // Free cells (0,0) and (1,1) touch only at a corner between two wall cells.
  const FreeSpace free_space(lattice, std::vector<std::uint8_t>{1, 0, 0, 1});
  CHECK(free_space.move_target(0, 1) == -1);
  const ConstraintReport report = check_constraints(lattice, free_space, MacroStates(std::vector<int>(4, 0)));
  CHECK_FALSE(report.m.c1.holds);
}

TEST_CASE("a macro-state with more neighbours than actions violates C3", "[constraints]") {
  // A 3 x 3 block in the middle of a 9 x 9 lattice surrounded by 1 x 1 macro-states: 16 neighbours for 8
  // actions.
  const Lattice lattice(LatticeKind::square8, Rect{0, 0, 9, 9}, 9, 9);
  const FreeSpace free_space(lattice, std::vector<std::uint8_t>(81, 1));
  std::vector<int> table(81);
  int next = 1;
  for (int c = 0; c < 81; ++c) {
    const int col = lattice.col_of(c);
    const int row = lattice.row_of(c);
    table[c] = (col >= 3 && col < 6 && row >= 3 && row < 6) ? 0 : next++;
  }
  const ConstraintReport report = check_constraints(lattice, free_space, MacroStates(table));
  CHECK_FALSE(report.m.c3.holds);
  CHECK_THAT(report.m.c3.offenders.front(), Catch::StartsWith("m0: 16 neighbours for 8 actions"));
}

TEST_CASE("six neighbours all to the east cannot each have an action of their own", "[constraints]") {
  // m0 is the left half of a 6 x 6 lattice; the right half is six one-row macro-states. Seen from m0's
  // centroid they lie between -51 and +51 degrees, where only S, SE, E, NE and N are less than 45 degrees
  // away: five actions for six neighbours, though 6 <= |A| = 8.
  const Lattice lattice(LatticeKind::square8, bounds, 6, 6);
  const FreeSpace free_space(lattice, std::vector<std::uint8_t>(36, 1));
  std::vector<int> table(36);
  for (int c = 0; c < 36; ++c) table[c] = lattice.col_of(c) < 3 ? 0 : 1 + lattice.row_of(c);
  const ConstraintReport report = check_constraints(lattice, free_space, MacroStates(table));
  CHECK_FALSE(report.m.c3.holds);
  REQUIRE_FALSE(report.m.c3.offenders.empty());
  CHECK_THAT(report.m.c3.offenders.front(),
             Catch::StartsWith("m0: its 6 neighbours cannot each have an action"));
  // Three rows of two instead of six rows: three neighbours, enough actions.
  for (int c = 0; c < 36; ++c) table[c] = lattice.col_of(c) < 3 ? 0 : 1 + lattice.row_of(c) / 2;
  CHECK(check_constraints(lattice, free_space, MacroStates(table)).m.c3.holds);
}

TEST_CASE("hex macro-states: straight blocks are compact, an L is not", "[constraints][hex]") {
  const Lattice lattice(LatticeKind::hex6, Rect{0, 0, 10, 10}, 12, 12);
  const FreeSpace free_space(lattice, std::vector<std::uint8_t>(144, 1));
  CHECK(check_constraints(lattice, free_space, MacroStates(blocks(lattice, 4, 4))).m.c1.holds);
  std::vector<int> table(144, 1);
  for (int c = 0; c < 144; ++c) {
    if (lattice.row_of(c) < 2 || lattice.col_of(c) < 2) table[c] = 0;
  }
  CHECK_FALSE(check_constraints(lattice, free_space, MacroStates(table)).m.c1.holds);
}

TEST_CASE("every shipped scenario loads and satisfies all constraints on S and M", "[constraints]") {
  int files = 0;
  for (const std::filesystem::path& file : cfq::test::shipped_scenarios(cfq::test::Named::in_the_file)) {
    // The floors study's plans are checked below, with each method of deriving macro-states.
    if (file.parent_path().filename() == "floors") continue;
    ++files;
    for (auto& s : cfq::experiment::load_scenarios(file)) {
      INFO(file.string() << " variant " << s.variant);
      // The task's space, as the runner has it: pockets the goal cannot be reached from are closed.
      const cfq::world::Layout layout(std::move(s));
      const ConstraintReport report = check_constraints(layout.lattice(), layout.free_space(),
                                                        *cfq::experiment::build_macro_states(layout));
      INFO(to_text(report));
      CHECK(report.all_hold());
    }
  }
  CHECK(files >= 8);
}

TEST_CASE(
    "the floors study: macro-states derived by either method hold C1-C3 on every floor at the default "
    "target, "
    "at target 24 the rooms method breaks C3 on the rotated lab and the scanned offices (docs/maps.md)",
    "[constraints]") {
  int floors = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(cfq::test::source_dir() / "scenarios/floors")) {
    if (entry.path().extension() != ".yaml" || entry.path().string().find("-map.yaml") != std::string::npos)
      continue;
    ++floors;
    for (const char* method : {"rooms", "distance"}) {
      for (const char* target : {"auto", "24"}) {
        const cfq::world::Layout layout(
            cfq::experiment::load_scenarios(entry.path(), {std::string("macro_states.auto.method=") + method,
                                                           std::string("macro_states.auto.target=") + target})
                .front());
        const ConstraintReport report = check_constraints(layout.lattice(), layout.free_space(),
                                                          *cfq::experiment::build_macro_states(layout));
        INFO(entry.path().filename().string() << " " << method << " " << target << "\n" << to_text(report));
        // With few macro-states the rooms method's rectangles staircase along the slanted walls of the
        // rotated lab and of the scanned offices.
        const bool staircase =
            std::string(method) == "rooms" && std::string(target) == "24" &&
            (entry.path().filename() == "rotated-lab.yaml" || entry.path().filename() == "scan-offices.yaml");
        CHECK(report.m.c1.holds);
        CHECK(report.m.c3.holds != staircase);
      }
    }
  }
  CHECK(floors == 7);
}

TEST_CASE("a derived partition covers every free cell: the distance method on the open hall at target 125",
          "[constraints]") {
  // The C3 repair once moved its pieces out and kept the empty shells when nothing could be cut further:
  // 17,555 of the hall's 18,702 free cells were left without a macro-state, and CFQ read Q(-1, a).
  const cfq::world::Layout layout(
      cfq::experiment::load_scenarios(cfq::test::source_dir() / "scenarios/maps/hall.yaml",
                                      {"macro_states.auto.method=distance", "macro_states.auto.target=125"})
          .front());
  const auto macro_states = cfq::experiment::build_macro_states(layout);
  long long uncovered = 0;
  for (int c = 0; c < layout.lattice().num_cells(); ++c) {
    uncovered += layout.free_space().is_free(c) && macro_states->of(c) < 0;
  }
  CHECK(uncovered == 0);
  CHECK(macro_states->count() >= 60);
}
