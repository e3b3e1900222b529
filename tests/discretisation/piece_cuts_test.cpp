// The distance method's second stage: pieces cut by straight lines (piece_cuts).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <numeric>

#include "cfq/discretisation/piece_cuts.hpp"

using namespace cfq;
using namespace cfq::discretisation;

namespace {

Piece all_cells(const Lattice& lattice) {
  Piece cells(lattice.num_cells());
  std::iota(cells.begin(), cells.end(), 0);
  return cells;
}

}  // namespace

TEST_CASE("a corridor is cut into segments no longer than three times their width", "[macro][segmentation]") {
  // 40 x 4 cells of open corridor, the target's share its whole: cut while longer than 3 x wide.
  const Lattice lattice(LatticeKind::square8, scenario::Rect{0.0, 0.0, 8.0, 0.8}, 40, 4);
  const FreeSpace free_space(lattice, std::vector<std::uint8_t>(lattice.num_cells(), 1));
  PieceCutter cutter(lattice, free_space, 160.0);
  const std::vector<Piece> segments = cutter.cut_all({all_cells(lattice)});
  REQUIRE(segments.size() >= 4);
  std::size_t cells = 0;
  for (const Piece& segment : segments) {
    const CellBox box = bounding_box(lattice, segment);
    CHECK(box.rows() == 4);          // cut across, never along
    CHECK(box.cols() <= 3 * 4 + 1);  // no longer than 3 x its width (to the lattice's half cell)
    CHECK(segment.size() == static_cast<std::size_t>(box.cols() * box.rows()));  // a rectangle
    cells += segment.size();
  }
  CHECK(cells == 160);
}

TEST_CASE("a square room is halved at a balanced line, and cut_to halves the largest until the target",
          "[macro][segmentation]") {
  const Lattice lattice(LatticeKind::square8, scenario::Rect{0.0, 0.0, 2.0, 2.0}, 10, 10);
  const FreeSpace free_space(lattice, std::vector<std::uint8_t>(lattice.num_cells(), 1));
  PieceCutter cutter(lattice, free_space, 25.0);
  const std::vector<Piece> halves = cutter.cut(all_cells(lattice));
  REQUIRE(halves.size() == 2);
  CHECK(halves[0].size() == 50);
  CHECK(halves[1].size() == 50);
  const std::vector<Piece> quarters = cutter.cut_to({all_cells(lattice)}, 4);
  REQUIRE(quarters.size() == 4);
  for (const Piece& quarter : quarters) CHECK(quarter.size() == 25);
  // A full square fills its hull (grown by half a cell all round): solidity 1.
  CHECK(cutter.solidity(all_cells(lattice)) == Approx(1.0));
}
