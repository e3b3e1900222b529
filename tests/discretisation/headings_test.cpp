#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "cfq/discretisation/headings.hpp"

using cfq::discretisation::Headings;
using cfq::scenario::Vec2;

namespace {

Vec2 at_angle(double degrees, double speed) {
  const double a = degrees * std::numbers::pi / 180.0;
  return {speed * std::cos(a), speed * std::sin(a)};
}

}  // namespace

TEST_CASE("one heading is the paper's positional S: one bin whatever the velocity",
          "[discretisation][headings]") {
  const Headings one(1, 0.1);
  CHECK(one.bins() == 1);
  CHECK(one.bin(Vec2(0, 0)) == 0);
  CHECK(one.bin(Vec2(-3, 2)) == 0);
  CHECK(one.rest_bin() == 0);
}

TEST_CASE("K sectors centred on the actions' directions, counter-clockwise from east, plus at rest",
          "[discretisation][headings]") {
  const Headings eight(8, 0.1);
  CHECK(eight.bins() == 9);
  CHECK(eight.rest_bin() == 8);
  // The compass directions fall in the sector of the action pointing there (E NE N NW W SW S SE).
  for (int k = 0; k < 8; ++k) CHECK(eight.bin(at_angle(45.0 * k, 1.0)) == k);
  // Sector 0 spans [-22.5, 22.5) degrees: the edges go to the counter-clockwise side.
  CHECK(eight.bin(at_angle(22.4, 1.0)) == 0);
  CHECK(eight.bin(at_angle(22.6, 1.0)) == 1);
  CHECK(eight.bin(at_angle(-22.4, 1.0)) == 0);
  CHECK(eight.bin(at_angle(-22.6, 1.0)) == 7);
  CHECK(eight.bin(at_angle(180.0, 1.0)) == 4);
  CHECK(eight.bin(at_angle(-180.0, 1.0)) == 4);
  // Below rest_speed the direction is noise: the rest bin.
  CHECK(eight.bin(at_angle(90.0, 0.099)) == 8);
  CHECK(eight.bin(at_angle(90.0, 0.101)) == 2);
  CHECK(eight.bin(Vec2(0, 0)) == 8);
  const Headings two(2, 0.0);
  CHECK(two.bin(Vec2(0, 0)) == 2);  // at rest even with threshold 0
  CHECK(two.bin(Vec2(1e-9, 0)) == 0);
  CHECK(two.bin(Vec2(0, 1)) == 1);  // 90 degrees: the edge, counter-clockwise side
  CHECK(two.bin(Vec2(-1, 0.1)) == 1);
}

TEST_CASE("headings outside 1-16 and a negative rest speed are refused", "[discretisation][headings]") {
  CHECK_THROWS_AS(Headings(0, 0.1), std::invalid_argument);
  CHECK_THROWS_AS(Headings(17, 0.1), std::invalid_argument);
  CHECK_THROWS_AS(Headings(8, -1.0), std::invalid_argument);
  CHECK(Headings(16, 0.1).bins() == 17);
}
