// macro_states.auto with method distance: rooms found from the clearance, scored against rooms known by
// construction (the benchmark's recall and precision), on a floor along the lattice and on one rotated by 30
// degrees; C1-C3 hold.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "cfq/discretisation/constraints.hpp"
#include "cfq/discretisation/room_segmentation.hpp"
#include "cfq/discretisation/segmentation_score.hpp"

using namespace cfq;
using namespace cfq::discretisation;

namespace {

// Three rooms in a row, 4 m x 4 m, 0.2 m walls with 0.8 m doors, on 0.1 m cells, rotated by `angle` about the
// floor's centre inside a 20 m x 20 m lattice. The rooms as a raster at 0.05 m: each room's interior (its
// walls and doorways in none).
struct Floor {
  Lattice lattice;
  FreeSpace free_space;
  RoomRaster truth;
};

// Which room (0-2) a point of the unrotated floor lies in, -1 on a wall or outside, -2 in a doorway.
int room_at(double x, double y) {
  if (y < 0.0 || y > 4.0 || x < 0.0 || x > 12.4) return -1;
  for (int room = 0; room < 3; ++room) {
    const double x0 = room * 4.2;
    if (x >= x0 && x <= x0 + 4.0) return room;
    // The wall after room `room`, x0 + 4.0 to x0 + 4.2, with its door at y 1.6-2.4.
    if (room < 2 && x > x0 + 4.0 && x < x0 + 4.2) return y > 1.6 && y < 2.4 ? -2 : -1;
  }
  return -1;
}

Floor floor_at(double angle) {
  const Lattice lattice(LatticeKind::square8, scenario::Rect{0.0, 0.0, 20.0, 20.0}, 200, 200);
  const scenario::Vec2 centre(10.0, 10.0);
  const scenario::Vec2 floor_centre(6.2, 2.0);
  const double c = std::cos(-angle);
  const double s = std::sin(-angle);
  const auto unrotated = [&](const scenario::Vec2& p) -> scenario::Vec2 {
    const scenario::Vec2 d = p - centre;
    return scenario::Vec2(c * d.x() - s * d.y(), s * d.x() + c * d.y()) + floor_centre;
  };
  std::vector<std::uint8_t> free(lattice.num_cells(), 0);
  for (int cell = 0; cell < lattice.num_cells(); ++cell) {
    const scenario::Vec2 p = unrotated(lattice.centre(cell));
    // A cell is free when its centre is half a cell clear of every wall: inside a room or a doorway.
    free[cell] = room_at(p.x(), p.y()) != -1 && room_at(p.x() + 0.05, p.y()) != -1 &&
                         room_at(p.x() - 0.05, p.y()) != -1 && room_at(p.x(), p.y() + 0.05) != -1 &&
                         room_at(p.x(), p.y() - 0.05) != -1
                     ? 1
                     : 0;
  }
  FreeSpace free_space(lattice, free);
  const int pixels = 400;
  std::vector<std::uint8_t> white(static_cast<std::size_t>(pixels) * pixels, 0);
  std::vector<int> which(white.size(), -1);
  for (int y = 0; y < pixels; ++y) {
    for (int x = 0; x < pixels; ++x) {
      const scenario::Vec2 p = unrotated(scenario::Vec2((x + 0.5) * 0.05, (y + 0.5) * 0.05));
      white[static_cast<std::size_t>(y) * pixels + x] = room_at(p.x(), p.y()) >= 0 ? 1 : 0;
    }
  }
  RoomRaster truth = rooms_of(white, pixels, pixels, scenario::Vec2::Zero(), 0.05, 400);
  return {lattice, std::move(free_space), std::move(truth)};
}

}  // namespace

TEST_CASE(
    "the distance method finds three rooms joined by doors, along the lattice and rotated by 30 degrees",
    "[macro][segmentation]") {
  for (const double degrees : {0.0, 30.0}) {
    INFO("rotated by " << degrees << " degrees");
    const Floor floor = floor_at(degrees * std::numbers::pi / 180.0);
    REQUIRE(floor.truth.rooms == 3);
    const std::vector<int> table = distance_partition(floor.lattice, floor.free_space, 3);
    const MacroStates macro(table);
    CHECK(macro.count() == 3);
    const SegmentationScore score = score_segmentation(floor.lattice, macro, floor.truth);
    // Each room is one macro-state (its half of each doorway is no room of the truth): measured 1.00 both
    // ways.
    CHECK(score.mean_recall > 0.95);
    CHECK(score.mean_precision > 0.95);
    const LevelReport report = check_macro_level(floor.lattice, floor.free_space, macro);
    CHECK(report.all_hold());
    // A target of 6 halves each room: recall falls (measured 0.65 and 0.66), precision stays at 1.00.
    const MacroStates six(distance_partition(floor.lattice, floor.free_space, 6));
    CHECK(six.count() == 6);
    const SegmentationScore halves = score_segmentation(floor.lattice, six, floor.truth);
    CHECK(halves.mean_recall < 0.7);
    CHECK(halves.mean_precision > 0.95);
  }
}

TEST_CASE("the score: one macro-state over two rooms has the recall of both and half the precision",
          "[macro][segmentation]") {
  // Two rooms of 10 x 10 pixels side by side on a 2 x 1 lattice of 1 m cells at 0.1 m pixels; one
  // macro-state over both.
  std::vector<std::uint8_t> white(20 * 10, 1);
  for (int y = 0; y < 10; ++y) white[static_cast<std::size_t>(y) * 20 + 10] = 0;  // a line between them
  const RoomRaster truth = rooms_of(white, 20, 10, scenario::Vec2::Zero(), 0.1, 10);
  REQUIRE(truth.rooms == 2);
  const Lattice lattice(LatticeKind::square8, scenario::Rect{0.0, 0.0, 2.0, 1.0}, 2, 1);
  const SegmentationScore one = score_segmentation(lattice, MacroStates(std::vector<int>{0, 0}), truth);
  CHECK(one.mean_recall == Approx(1.0));
  CHECK(one.mean_precision == Approx(100.0 / 190.0));
  const SegmentationScore two = score_segmentation(lattice, MacroStates(std::vector<int>{0, 1}), truth);
  CHECK(two.mean_recall == Approx(1.0));
  CHECK(two.mean_precision == Approx(1.0));
}
