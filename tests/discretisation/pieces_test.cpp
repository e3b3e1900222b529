// Pieces of free space: their connected parts (pieces).
#include <catch2/catch.hpp>

#include <cstdint>

#include "cfq/discretisation/pieces.hpp"

using namespace cfq;
using namespace cfq::discretisation;

TEST_CASE("a piece's connected parts are joined by moves inside it", "[macro][segmentation]") {
  // A 5 x 1 corridor of square4 cells with a wall at cell 2: the piece {0, 1, 3, 4} has two parts, {0, 1} and
  // {3, 4}; the piece {0, 4} two of one cell (cells 1-3 are not in it, so no move joins them).
  const Lattice lattice(LatticeKind::square4, scenario::Rect{0.0, 0.0, 5.0, 1.0}, 5, 1);
  const FreeSpace free_space(lattice, std::vector<std::uint8_t>{1, 1, 0, 1, 1});
  PieceComponents components(free_space);
  CHECK(components.of({0, 1, 3, 4}) == std::vector<Piece>{{0, 1}, {3, 4}});
  CHECK(components.of({0, 4}) == std::vector<Piece>{{0}, {4}});
  // Called again, the scratch marks of the calls before do not leak into it.
  CHECK(components.of({3, 4}) == std::vector<Piece>{{3, 4}});
  CHECK(components.of({}).empty());
}
