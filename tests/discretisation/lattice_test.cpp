#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "cfq/discretisation/lattice.hpp"

using cfq::discretisation::Lattice;
using cfq::scenario::LatticeKind;
using cfq::scenario::Rect;
using cfq::scenario::Vec2;

namespace {

const Rect bounds{0.0, 0.0, 10.0, 10.0};

Lattice make(LatticeKind kind) {
  // Hex rows 2/sqrt(3) times as many as columns give regular hexagons on a square world.
  return kind == LatticeKind::hex6 ? Lattice(kind, bounds, 20, 23) : Lattice(kind, bounds, 20, 20);
}

}  // namespace

TEST_CASE("s(centre(c)) == c for every cell of every lattice", "[lattice]") {
  for (const LatticeKind kind : {LatticeKind::square8, LatticeKind::square4, LatticeKind::hex6}) {
    const Lattice lattice = make(kind);
    for (int c = 0; c < lattice.num_cells(); ++c) REQUIRE(lattice.cell_of(lattice.centre(c)) == c);
  }
}

TEST_CASE("neighbour relations are symmetric, with the opposite action", "[lattice]") {
  for (const LatticeKind kind : {LatticeKind::square8, LatticeKind::square4, LatticeKind::hex6}) {
    const Lattice lattice = make(kind);
    const int half = lattice.num_actions() / 2;
    for (int c = 0; c < lattice.num_cells(); ++c) {
      for (int a = 0; a < lattice.num_actions(); ++a) {
        const int n = lattice.neighbour(c, a);
        if (n < 0) continue;
        REQUIRE(lattice.neighbour(n, (a + half) % lattice.num_actions()) == c);
      }
    }
  }
}

TEST_CASE("interior cells have 8, 4 and 6 neighbours, border cells fewer", "[lattice]") {
  CHECK(make(LatticeKind::square8).neighbours(make(LatticeKind::square8).index(5, 5)).size() == 8);
  CHECK(make(LatticeKind::square4).neighbours(make(LatticeKind::square4).index(5, 5)).size() == 4);
  const Lattice hex = make(LatticeKind::hex6);
  CHECK(hex.neighbours(hex.index(5, 5)).size() == 6);
  CHECK(hex.neighbours(hex.index(5, 6)).size() == 6);
  const Lattice sq = make(LatticeKind::square8);
  CHECK(sq.neighbours(sq.index(0, 0)).size() == 3);
  CHECK(sq.neighbours(sq.index(0, 5)).size() == 5);
  CHECK(make(LatticeKind::square4).neighbours(0).size() == 2);
  CHECK(hex.neighbours(hex.index(0, 0)).size() == 2);  // even row: E, NE
  CHECK(hex.neighbours(hex.index(0, 1)).size() == 5);  // odd row, shifted east: all but W
}

TEST_CASE("action directions point from a cell's centre to its neighbour's", "[lattice]") {
  for (const LatticeKind kind : {LatticeKind::square8, LatticeKind::square4, LatticeKind::hex6}) {
    const Lattice lattice = make(kind);
    const int c = lattice.index(7, 8);
    for (int a = 0; a < lattice.num_actions(); ++a) {
      const Vec2 d = (lattice.centre(lattice.neighbour(c, a)) - lattice.centre(c)).normalized();
      CHECK((d - lattice.action_direction(a)).norm() < 1e-12);
      CHECK(std::abs(lattice.action_direction(a).norm() - 1.0) < 1e-12);
    }
  }
  const Lattice sq = make(LatticeKind::square8);
  CHECK(sq.action_name(0) == "E");
  CHECK(sq.action_direction(2).y() == Approx(1.0));  // N
  CHECK(sq.action_direction(1).x() == Approx(std::sqrt(0.5)));
}

TEST_CASE("hex geometry: regular hexagons 60 degrees apart, equal neighbour distances", "[lattice][hex]") {
  // cols 20 over 10 m: pitch 10 / 20.5; rows chosen so that the row spacing is pitch * sqrt(3) / 2.
  const double pitch = 10.0 / 20.5;
  const int rows = 20;
  const Rect b{0.0, 0.0, 10.0, rows * pitch * std::numbers::sqrt3 / 2.0};
  const Lattice hex(LatticeKind::hex6, b, 20, rows);
  for (int a = 0; a < 6; ++a) {
    const double angle = std::atan2(hex.action_direction(a).y(), hex.action_direction(a).x());
    const double expected = a * std::numbers::pi / 3.0;
    CHECK(std::remainder(angle - expected, 2.0 * std::numbers::pi) == Approx(0.0).margin(1e-12));
  }
  const int c = hex.index(6, 7);
  for (const int n : hex.neighbours(c)) CHECK((hex.centre(n) - hex.centre(c)).norm() == Approx(pitch));
  // The hexagon's vertices are at circumradius pitch / sqrt(3) from its centre, and it tiles: area = pitch x
  // row gap.
  const auto polygon = hex.polygon(c);
  REQUIRE(polygon.vertices.size() == 6);
  for (const Vec2& v : polygon.vertices)
    CHECK((v - hex.centre(c)).norm() == Approx(pitch / std::numbers::sqrt3));
  CHECK(std::abs(polygon.signed_area()) == Approx(hex.cell_area()));
}

TEST_CASE("s(x) puts each point in the cell whose region holds it", "[lattice]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (const LatticeKind kind : {LatticeKind::square8, LatticeKind::hex6}) {
    const Lattice lattice = make(kind);
    for (int i = 0; i < 2000; ++i) {
      const Vec2 p(u(rng), u(rng));
      const int c = lattice.cell_of(p);
      REQUIRE(c >= 0);
      // Away from the border (where hex cells are clipped) the cell's polygon holds the point.
      const bool interior = p.x() > 1.0 && p.x() < 9.0 && p.y() > 1.0 && p.y() < 9.0;
      if (kind == LatticeKind::square8 || interior) REQUIRE(lattice.polygon(c).contains(p));
    }
  }
  const Lattice sq = make(LatticeKind::square8);
  CHECK(sq.cell_of(Vec2(10.0, 10.0)) == sq.num_cells() - 1);  // the far bounds are closed
  CHECK(sq.cell_of(Vec2(-0.01, 5.0)) == -1);
  CHECK(sq.cell_of(Vec2(5.0, 10.01)) == -1);
  CHECK(sq.cell_of(Vec2(0.0, 0.0)) == 0);
  CHECK(sq.cell_of(Vec2(0.5, 0.0)) == 1);  // cells are half-open: x = 0.5 starts column 1
}

TEST_CASE("invalid lattice parameters are rejected", "[lattice]") {
  CHECK_THROWS_AS(Lattice(LatticeKind::square8, bounds, 0, 10), std::invalid_argument);
  CHECK_THROWS_AS(Lattice(LatticeKind::square8, Rect{0, 0, 0, 1}, 10, 10), std::invalid_argument);
}
