#include <catch2/catch.hpp>

#include "cfq/discretisation/free_space.hpp"

using namespace cfq::discretisation;
using cfq::scenario::LatticeKind;
using cfq::scenario::Rect;
using cfq::scenario::Vec2;

TEST_CASE("a cell is a wall when a wall holds its centre", "[free_space]") {
  const Lattice lattice(LatticeKind::square8, Rect{0, 0, 10, 10}, 10, 10);
  cfq::scenario::WorldConfig world;
  world.bounds = lattice.bounds();
  // Covers x 2.4..2.6: the centre 2.5 of column 2 but no other column's centre.
  world.walls.push_back({{{2.4, 0.0}, {2.6, 0.0}, {2.6, 10.0}, {2.4, 10.0}}});
  // Thinner than a cell and between centres: invisible on the lattice.
  world.walls.push_back({{{5.1, 0.0}, {5.2, 0.0}, {5.2, 10.0}, {5.1, 10.0}}});
  const FreeSpace free_space(lattice, world);
  CHECK(free_space.free_count() == 90);
  CHECK_FALSE(free_space.is_free(lattice.index(2, 4)));
  CHECK(free_space.is_free(lattice.index(5, 4)));
}

TEST_CASE("moves: walls block, the border blocks, diagonals do not cut corners", "[free_space]") {
  const Lattice lattice(LatticeKind::square8, Rect{0, 0, 3, 3}, 3, 3);
  std::vector<std::uint8_t> free(9, 1);
  free[lattice.index(1, 0)] = 0;
  const FreeSpace fs(lattice, free);
  const int corner = lattice.index(0, 0);
  CHECK(fs.move_target(corner, 0) == -1);                   // E into the wall
  CHECK(fs.move_target(corner, 1) == -1);                   // NE past the wall's corner
  CHECK(fs.move_target(corner, 2) == lattice.index(0, 1));  // N
  CHECK(fs.move_target(corner, 4) == -1);                   // W: the border
  CHECK(fs.move_target(lattice.index(0, 1), 7) == -1);      // SE into the wall
  CHECK(fs.move_target(lattice.index(0, 1), 0) == lattice.index(1, 1));
  const std::vector<int> d = fs.distances_to({lattice.index(2, 0)});
  CHECK(d[lattice.index(2, 0)] == 0);
  // N, E, E, S: the shortcut SE from (1,1) to (2,0) passes the wall's corner.
  CHECK(d[corner] == 4);
  CHECK(d[lattice.index(1, 0)] == -1);
}
