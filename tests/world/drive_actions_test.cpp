#include "cfq/world/drive_actions.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "support/layouts.hpp"

using namespace cfq;

namespace {

world::DriveActions burger(const std::string& commands = "") {
  const auto layout = test::layout_from(
      "name: r\nworld: {bounds: [0, 0, 2, 2]}\ngoal: {rect: [1.5, 1.5, 2, 2]}\nrobot: {preset: "
      "turtlebot3_burger" +
      commands + "}\ndiscretisation: {cells: [20, 20]}\nmacro_states: {uniform: [1, 1]}\n");
  return layout->actions();
}

}  // namespace

TEST_CASE("drive actions: every (speed, turn rate) pair but rest, speeds outer, named in m/s and rad/s",
          "[world][differential]") {
  const world::DriveActions a = burger();
  REQUIRE(a.differential());
  REQUIRE(a.size() == 5);
  CHECK(a.name(0) == "v0/w-2.84");
  CHECK(a.name(2) == "v0.22/w-2.84");
  CHECK(a.name(4) == "v0.22/w2.84");
  CHECK(a.speed(3) == Approx(0.22));
  CHECK(a.turn_rate(3) == 0.0);
  // With reverse: 3 speeds x 3 turn rates - rest = 8.
  const world::DriveActions r = burger(", commands: {speeds: [-1, 0, 1]}");
  CHECK(r.size() == 8);
  CHECK(r.speed(0) == Approx(-0.22));
}

TEST_CASE("drive actions: a command that reverses the motion or the turn is more than 90 degrees away",
          "[world][differential]") {
  const world::DriveActions a = burger(", commands: {speeds: [-1, 0, 1]}");
  // Action order: (-1, -1) (-1, 0) (-1, 1) (0, -1) (0, 1) (1, -1) (1, 0) (1, 1).
  const auto dot = [&](int i, int j) { return a.vector(i).dot(a.vector(j)); };
  CHECK(dot(7, 5) < 0.0);                         // forward left against forward right: the turn reversed
  CHECK(dot(4, 3) < 0.0);                         // left in place against right in place
  CHECK(dot(6, 1) < 0.0);                         // straight on against straight back
  CHECK(dot(7, 6) > 0.0);                         // forward left and straight on: compatible
  CHECK(dot(4, 6) == Approx(0.0).margin(1e-12));  // a turn in place and straight on: at 90 degrees
}

TEST_CASE("drive actions: a command's motion turns its heading by 22.5 degrees on the move, 45 in place (D5)",
          "[world][differential]") {
  const world::DriveActions a = burger(", commands: {speeds: [-1, 0, 1]}");
  // Action order: (-1, -1) (-1, 0) (-1, 1) (0, -1) (0, 1) (1, -1) (1, 0) (1, 1).
  const auto angle = [&](int i) { return std::atan2(a.motion(i).y(), a.motion(i).x()); };
  CHECK(angle(6) == Approx(0.0).margin(1e-12));                           // straight on: along the heading
  CHECK(angle(7) == Approx(std::numbers::pi / 8.0));                      // forward left
  CHECK(angle(5) == Approx(-std::numbers::pi / 8.0));                     // forward right
  CHECK(angle(4) == Approx(std::numbers::pi / 4.0 + 1e-6));               // left in place
  CHECK(std::abs(angle(1)) == Approx(std::numbers::pi));                  // straight back
  CHECK(angle(2) == Approx(-std::numbers::pi + std::numbers::pi / 8.0));  // back, turning left
  const auto dot = [&](int i, int j) { return a.motion(i).dot(a.motion(j)); };
  // What D5 changes against D1's command vectors: a forward turn and a turn in place the other way are
  // within 90 degrees (the flow may turn against the macro action's turn, along a wall), a forward left and
  // a forward right turn too; a left and a right turn in place are not, nor straight on and straight back.
  CHECK(dot(7, 3) > 0.0);
  CHECK(a.vector(7).dot(a.vector(3)) < 0.0);
  CHECK(dot(7, 5) > 0.0);
  CHECK(dot(4, 3) < 0.0);
  CHECK(dot(6, 1) < 0.0);
  // A holonomic robot's motions are its directions.
  const auto disc = test::layout_from(
      "name: r\nworld: {bounds: [0, 0, 2, 2]}\ngoal: {rect: [1.5, 1.5, 2, 2]}\ndiscretisation: {cells: [20, "
      "20]}\nmacro_states: {uniform: [1, 1]}\n");
  for (int i = 0; i < disc->actions().size(); ++i)
    CHECK(disc->actions().motion(i) == disc->actions().vector(i));
}

TEST_CASE(
    "drive actions: steering turns in place beyond the threshold, turns forward within it, else straight",
    "[world][differential]") {
  const world::DriveActions a = burger();
  const double straight_within = std::numbers::pi / 8.0;
  CHECK(a.steer(0.1, straight_within) == 3);   // straight on
  CHECK(a.steer(0.5, straight_within) == 4);   // forward, turning left
  CHECK(a.steer(-0.5, straight_within) == 2);  // forward, turning right
  CHECK(a.steer(1.0, straight_within) == 1);   // beyond 45 degrees: left in place
  CHECK(a.steer(-2.0, straight_within) == 0);  // right in place
  CHECK(a.steer(2.0, straight_within, 3.0 * std::numbers::pi / 4.0) == 4);  // CFQ's 135 degrees (D1)
}

TEST_CASE("drive actions: a forward turn's rate in proportion to the error, full from 90 degrees (D6)",
          "[world][differential]") {
  // Five turn rates: 0-3 in place (-1, -0.5, 0.5, 1), 4 v/-1, 5 v/-0.5, 6 straight, 7 v/0.5, 8 v/1.
  const world::DriveActions a = burger(", commands: {turn_rates: [-1, -0.5, 0, 0.5, 1]}");
  REQUIRE(a.size() == 9);
  const double half_sector = std::numbers::pi / 8.0;
  const double cfq_rotate = 3.0 * std::numbers::pi / 4.0;
  CHECK(a.steer(std::numbers::pi / 4.0, half_sector, cfq_rotate) == 7);   // 45 degrees: half the rate
  CHECK(a.steer(-std::numbers::pi / 4.0, half_sector, cfq_rotate) == 5);  // the same to the right
  CHECK(a.steer(std::numbers::pi / 2.0, half_sector, cfq_rotate) == 8);   // 90 degrees: the full rate
  CHECK(a.steer(-std::numbers::pi / 2.0, half_sector, cfq_rotate) == 4);
  CHECK(a.steer(3.0 * std::numbers::pi / 8.0, half_sector, cfq_rotate) ==
        8);                                           // 0.75 of the way: a tie, faster
  CHECK(a.steer(0.1, half_sector, cfq_rotate) == 6);  // within half a sector: straight
  CHECK(a.steer(2.5, half_sector, cfq_rotate) == 3);  // beyond 135 degrees: in place, full
  // With the preset's three turn rates the forward turn is the full one whatever the error, as before.
  const world::DriveActions three = burger();
  CHECK(three.steer(std::numbers::pi / 4.0, half_sector, cfq_rotate) == 4);
  CHECK(three.steer(-std::numbers::pi / 4.0, half_sector, cfq_rotate) == 2);
  // A slower forward speed is never chosen over the top one for the same turn.
  const world::DriveActions speeds = burger(", commands: {speeds: [0, 0.5, 1], turn_rates: [-1, 0, 1]}");
  CHECK(speeds.speed(speeds.steer(std::numbers::pi / 4.0, half_sector, cfq_rotate)) == Approx(0.22));
}
