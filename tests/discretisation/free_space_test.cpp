#include <catch2/catch.hpp>

#include "cfq/discretisation/free_space.hpp"

using namespace cfq::discretisation;
using cfq::scenario::LatticeKind;
using cfq::scenario::Rect;
using cfq::scenario::Vec2;

TEST_CASE("occupancy centre: a cell is a wall when a wall holds its centre", "[free_space]") {
  const Lattice lattice(LatticeKind::square8, Rect{0, 0, 10, 10}, 10, 10);
  cfq::scenario::WorldConfig world;
  world.bounds = lattice.bounds();
  world.occupancy = cfq::scenario::OccupancyRule::centre;
  // Covers x 2.4..2.6: the centre 2.5 of column 2 but no other column's centre.
  world.walls.push_back({{{2.4, 0.0}, {2.6, 0.0}, {2.6, 10.0}, {2.4, 10.0}}});
  // Thinner than a cell and between centres: invisible on the lattice.
  world.walls.push_back({{{5.1, 0.0}, {5.2, 0.0}, {5.2, 10.0}, {5.1, 10.0}}});
  const FreeSpace free_space(lattice, world);
  CHECK(free_space.free_count() == 90);
  CHECK_FALSE(free_space.is_free(lattice.index(2, 4)));
  CHECK(free_space.is_free(lattice.index(5, 4)));
}

TEST_CASE("occupancy any: a cell is a wall when a wall overlaps it with positive area", "[free_space]") {
  const Lattice lattice(LatticeKind::square8, Rect{0, 0, 10, 10}, 10, 10);
  cfq::scenario::WorldConfig world;
  world.bounds = lattice.bounds();
  // Thinner than a cell and between centres: still closes column 5.
  world.walls.push_back({{{5.1, 0.0}, {5.2, 0.0}, {5.2, 10.0}, {5.1, 10.0}}});
  // On the line between columns 7 and 8, touching both with zero area: closes neither.
  world.walls.push_back({{{8.0, 0.0}, {8.0, 10.0}, {7.99999999, 5.0}}});
  // A tilted sliver crossing the corner of cell (1, 1) only.
  world.walls.push_back({{{1.9, 1.95}, {2.05, 2.1}, {1.95, 2.2}}});
  const FreeSpace free_space(lattice, world);
  CHECK_FALSE(free_space.is_free(lattice.index(5, 4)));
  CHECK(free_space.is_free(lattice.index(7, 4)));
  CHECK(free_space.is_free(lattice.index(8, 4)));
  CHECK_FALSE(free_space.is_free(lattice.index(1, 1)));
  CHECK_FALSE(free_space.is_free(lattice.index(2, 2)));
  CHECK_FALSE(free_space.is_free(lattice.index(1, 2)));
  CHECK(free_space.is_free(lattice.index(2, 1)));
  CHECK(free_space.free_count() == 100 - 10 - 3);
}

TEST_CASE("occupancy any: a one-pixel wall of a finer map stays closed on a coarser lattice",
          "[free_space]") {
  // A map of 0.02 m pixels with a wall one pixel thin at x 0.46..0.48 and a door at y 0.4..0.6, on a 0.1 m
  // lattice: no cell centre lies on the wall, so the centre rule opens it everywhere; any keeps it closed
  // but at the door.
  cfq::scenario::Raster raster;
  raster.resolution = 0.02;
  raster.width = 50;
  raster.height = 50;
  raster.occupied.assign(2500, 0);
  for (int row = 0; row < 50; ++row) {
    if (row < 20 || row >= 30) raster.occupied[row * 50 + 23] = 1;
  }
  cfq::scenario::WorldConfig world;
  world.bounds = Rect{0, 0, 1, 1};
  world.raster = raster;
  const Lattice lattice(LatticeKind::square8, world.bounds, 10, 10);
  const FreeSpace any(lattice, world);
  for (int row = 0; row < 10; ++row) {
    INFO("row " << row);
    CHECK(any.is_free(lattice.index(4, row)) == (row == 4 || row == 5));
  }
  world.occupancy = cfq::scenario::OccupancyRule::centre;
  const FreeSpace centre(lattice, world);
  CHECK(centre.free_count() == 100);
}

TEST_CASE("a pocket the goal cannot be reached from is closed in the task's free space", "[free_space]") {
  const Lattice lattice(LatticeKind::square8, Rect{0, 0, 5, 1}, 5, 1);
  std::vector<std::uint8_t> free{1, 1, 0, 1, 1};
  const FreeSpace fs(lattice, free);
  const FreeSpace task = fs.reachable_from({lattice.index(0, 0)});
  CHECK(fs.free_count() == 4);
  CHECK(task.free_count() == 2);
  CHECK_FALSE(task.is_free(3));
  CHECK(task.move_target(3, 0) == -1);
  CHECK(task.move_target(0, 0) == 1);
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
