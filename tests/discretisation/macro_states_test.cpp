#include <catch2/catch.hpp>

#include "cfq/discretisation/free_space.hpp"
#include "cfq/discretisation/macro_states.hpp"

using namespace cfq::discretisation;
using cfq::scenario::LatticeKind;
using cfq::scenario::MacroKind;
using cfq::scenario::MacroStatesConfig;
using cfq::scenario::Rect;

TEST_CASE("uniform blocks number macro-states row-major from the bottom", "[macro]") {
  const Lattice lattice(LatticeKind::square8, Rect{0, 0, 10, 10}, 10, 10);
  const FreeSpace free_space(lattice, std::vector<std::uint8_t>(100, 1));
  MacroStatesConfig config;
  config.blocks_x = 2;
  config.blocks_y = 5;
  const MacroStates m = MacroStates::build(lattice, free_space, config);
  CHECK(m.count() == 10);
  CHECK(m.of(lattice.index(0, 0)) == 0);
  CHECK(m.of(lattice.index(4, 1)) == 0);
  CHECK(m.of(lattice.index(5, 1)) == 1);
  CHECK(m.of(lattice.index(0, 2)) == 2);
  CHECK(m.of(lattice.index(9, 9)) == 9);
  for (const auto& cells : m.cells_of_each()) CHECK(cells.size() == 10);
}

TEST_CASE("rects take the cells whose centres they hold, wall cells may stay uncovered", "[macro]") {
  const Lattice lattice(LatticeKind::square8, Rect{0, 0, 4, 4}, 4, 4);
  std::vector<std::uint8_t> free(16, 1);
  free[lattice.index(3, 3)] = 0;
  const FreeSpace free_space(lattice, free);
  MacroStatesConfig config;
  config.kind = MacroKind::rects;
  config.rects = {{0, 0, 2, 4}, {2, 0, 4, 3}, {2, 3, 3, 4}};
  const MacroStates m = MacroStates::build(lattice, free_space, config);
  CHECK(m.count() == 3);
  CHECK(m.of(lattice.index(1, 3)) == 0);
  CHECK(m.of(lattice.index(3, 0)) == 1);
  CHECK(m.of(lattice.index(2, 3)) == 2);
  CHECK(m.of(lattice.index(3, 3)) == -1);
  config.rects.pop_back();
  CHECK_THROWS_WITH(MacroStates::build(lattice, free_space, config), Catch::Contains("(2, 3)"));
}

TEST_CASE("labels: one macro-state per grey level, image rows from the top", "[macro]") {
  const Lattice lattice(LatticeKind::square8, Rect{0, 0, 4, 4}, 4, 4);
  const FreeSpace free_space(lattice, std::vector<std::uint8_t>(16, 1));
  MacroStatesConfig config;
  config.kind = MacroKind::labels;
  // 2 x 2 image: top row 10, 200; bottom row 50, 50.
  config.labels = {2, 2, {10, 200, 50, 50}};
  const MacroStates m = MacroStates::build(lattice, free_space, config);
  CHECK(m.count() == 3);
  CHECK(m.of(lattice.index(0, 3)) == 0);  // level 10, top left
  CHECK(m.of(lattice.index(3, 3)) == 2);  // level 200, top right
  CHECK(m.of(lattice.index(0, 0)) == 1);  // level 50, bottom
  CHECK(m.of(lattice.index(3, 1)) == 1);
}

TEST_CASE("uniform blocks need not divide the lattice: boundaries at floor(i * n / k)", "[macro]") {
  const Lattice lattice(LatticeKind::square8, Rect{0, 0, 10, 10}, 10, 10);
  const FreeSpace free_space(lattice, std::vector<std::uint8_t>(100, 1));
  MacroStatesConfig config;
  config.blocks_x = 3;
  config.blocks_y = 1;
  const MacroStates m = MacroStates::build(lattice, free_space, config);
  CHECK(m.count() == 3);
  // Columns 0-2, 3-5 and 6-9: floor(10 / 3) = 3, floor(20 / 3) = 6.
  const std::vector<int> expected{0, 0, 0, 1, 1, 1, 2, 2, 2, 2};
  for (int col = 0; col < 10; ++col) CHECK(m.of(lattice.index(col, 7)) == expected[col]);
  config.blocks_x = 10;
  CHECK(MacroStates::build(lattice, free_space, config).count() == 10);
}

TEST_CASE("uniform blocks that exceed the lattice are rejected", "[macro]") {
  const Lattice lattice(LatticeKind::square8, Rect{0, 0, 10, 10}, 10, 10);
  const FreeSpace free_space(lattice, std::vector<std::uint8_t>(100, 1));
  MacroStatesConfig config;
  config.blocks_x = 11;
  CHECK_THROWS_AS(MacroStates::build(lattice, free_space, config), PartitionError);
}
