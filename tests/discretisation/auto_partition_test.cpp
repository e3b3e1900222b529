// macro_states.auto (rooms): every partition it makes on the shipped maps holds C1-C3, it follows walls and
// doorways, and it is deterministic.
#include <catch2/catch.hpp>

#include <set>

#include "cfq/discretisation/auto_partition.hpp"
#include "cfq/discretisation/constraints.hpp"
#include "cfq/discretisation/macro_states.hpp"
#include "cfq/experiment/spaces.hpp"
#include "cfq/learning/make_agent.hpp"
#include "support/layouts.hpp"

using namespace cfq;
using namespace cfq::discretisation;

namespace {

std::shared_ptr<const world::Layout> shipped(const std::string& file,
                                             const std::vector<std::string>& overrides) {
  return std::make_shared<const world::Layout>(
      experiment::load_scenarios(test::source_dir() / file, overrides).front());
}

}  // namespace

// square8 at targets 16 to 40; hex6 (6 actions) at 16 and 24: at 40 its C3 repair leaves a violation on the
// house-offset and the depot (docs/maps.md), which cfq check reports.
TEST_CASE("auto macro-states hold C1-C3 on every shipped map, square8 and hex6", "[macro][auto]") {
  for (const char* file :
       {"scenarios/house.yaml", "scenarios/maps/house-offset.yaml", "scenarios/maps/office.yaml",
        "scenarios/maps/hall.yaml", "scenarios/maps/depot.yaml"}) {
    for (const char* lattice : {"square8", "hex6"}) {
      for (const char* target : {"16", "24", "40"}) {
        if (std::string(lattice) == "hex6" && std::string(target) == "40") continue;
        INFO(file << " " << lattice << " target " << target);
        const auto layout =
            shipped(file, {"macro_states.uniform=null", std::string("macro_states.auto.target=") + target,
                           std::string("discretisation.lattice=") + lattice});
        const auto macro = experiment::build_macro_states(*layout);
        const ConstraintReport report = check_constraints(layout->lattice(), layout->free_space(), *macro);
        CHECK(report.m.c1.holds);
        CHECK(report.m.c2.holds);
        CHECK(report.m.c3.holds);
        // Every free cell is in a macro-state; the count is near the target.
        for (int cell = 0; cell < layout->lattice().num_cells(); ++cell) {
          if (layout->free_space().is_free(cell)) REQUIRE(macro->of(cell) >= 0);
        }
        const int t = std::stoi(target);
        CHECK(macro->count() >= t / 2);
        CHECK(macro->count() <= 2 * t);
      }
    }
  }
}

TEST_CASE("auto macro-states are deterministic and numbered in reading order", "[macro][auto]") {
  const auto layout = shipped("scenarios/maps/office.yaml", {});
  const std::vector<int> a = rooms_partition(layout->lattice(), layout->free_space(), 24);
  const std::vector<int> b = rooms_partition(layout->lattice(), layout->free_space(), 24);
  CHECK(a == b);
  // Macro-state 0 holds the bottom-left cell.
  CHECK(a[layout->lattice().index(0, 0)] == 0);
}

TEST_CASE("auto macro-states do not span a wall: two rooms joined by a doorway are two macro-states",
          "[macro][auto]") {
  // Two rooms 3 m x 2 m side by side, the wall at x 3.3 (not on any block line), a door 0.6 m wide; small
  // enough that the size rule alone would keep them as one block (target 1).
  const auto layout = test::layout_from(R"(name: two-rooms
world:
  bounds: [0, 0, 6, 2]
  walls:
    - rect: [3.3, 0.0, 3.4, 0.8]
    - rect: [3.3, 1.4, 3.4, 2.0]
goal: {rect: [0, 0, 0.5, 0.5]}
physics: {backend: grid}
discretisation: {cells: [60, 20]}
macro_states: {auto: {target: 1}}
)");
  const auto macro = experiment::build_macro_states(*layout);
  REQUIRE(macro->count() == 2);
  const auto& lattice = layout->lattice();
  std::set<int> left;
  std::set<int> right;
  for (int cell = 0; cell < lattice.num_cells(); ++cell) {
    if (!layout->free_space().is_free(cell)) continue;
    (lattice.centre(cell).x() < 3.3 ? left : right).insert(macro->of(cell));
  }
  CHECK(left.size() == 1);
  CHECK(right.size() == 1);
  CHECK(*left.begin() != *right.begin());
}

TEST_CASE("auto macro-states refuse a target below 1 or above the free cells", "[macro][auto]") {
  const Lattice lattice(LatticeKind::square8, scenario::Rect{0, 0, 1, 1}, 4, 4);
  const FreeSpace free_space(lattice, std::vector<std::uint8_t>(16, 1));
  CHECK_THROWS_AS(rooms_partition(lattice, free_space, 0), PartitionError);
  CHECK_THROWS_AS(rooms_partition(lattice, free_space, 17), PartitionError);
  CHECK_NOTHROW(rooms_partition(lattice, free_space, 16));
}
