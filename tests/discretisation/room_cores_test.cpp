// The distance method's first stage: the clearance, and rooms found as its saddles (room_cores).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>

#include "cfq/discretisation/room_cores.hpp"

using namespace cfq;
using namespace cfq::discretisation;

TEST_CASE("the clearance is the distance to the nearest wall", "[macro][segmentation]") {
  // A 1 m wide corridor of 0.1 m cells: its middle cells are 0.5 m from both walls.
  const Lattice lattice(LatticeKind::square8, scenario::Rect{0.0, 0.0, 4.0, 1.0}, 40, 10);
  const FreeSpace free_space(lattice, std::vector<std::uint8_t>(lattice.num_cells(), 1));
  const std::vector<double> d = clearance(lattice, free_space);
  CHECK(d[lattice.index(20, 0)] == Approx(0.05));
  CHECK(d[lattice.index(20, 4)] == Approx(0.45));
  CHECK(d[lattice.index(20, 5)] == Approx(0.45));
}

TEST_CASE("two rooms joined by a door are two rooms, the door's cells shared between them",
          "[macro][segmentation]") {
  // Two 3 m x 3 m rooms side by side at 0.1 m cells, a 0.2 m wall between them (columns 30-31) with a 0.8 m
  // door (rows 11-18): the clearance peaks at 1.5 m in each room and falls to 0.4 m in the door.
  const Lattice lattice(LatticeKind::square8, scenario::Rect{0.0, 0.0, 6.2, 3.0}, 62, 30);
  std::vector<std::uint8_t> free(lattice.num_cells(), 1);
  for (int row = 0; row < 30; ++row) {
    if (row >= 11 && row <= 18) continue;
    for (const int col : {30, 31}) free[lattice.index(col, row)] = 0;
  }
  const FreeSpace free_space(lattice, free);
  PieceComponents components(free_space);
  const std::vector<Piece> rooms = find_rooms(lattice, free_space, components);
  REQUIRE(rooms.size() == 2);
  CHECK(rooms[0].size() + rooms[1].size() == static_cast<std::size_t>(free_space.free_count()));
  // Each room holds its own side, and the border falls in the door (its columns 30-31).
  for (const Piece& room : rooms) {
    const int first_col = lattice.col_of(room.front());
    const bool left = first_col < 30;
    for (const int cell : room) {
      const int col = lattice.col_of(cell);
      CHECK((left ? col <= 31 : col >= 30));
    }
  }
}
