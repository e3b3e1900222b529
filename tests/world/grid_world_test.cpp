#include <catch2/catch.hpp>

#include <cmath>

#include "cfq/world/grid_world.hpp"
#include "support/layouts.hpp"

using namespace cfq;
using cfq::scenario::Vec2;

namespace {

std::string grid(const std::string& lattice, const std::string& extra = "") {
  return "name: g\nworld:\n  bounds: [0, 0, 9, 9]\n  walls:\n    - rect: [4, 6, 5, 7]\n" + extra +
         "goal: {rect: [0, 8, 1, 9]}\nstart: {points: [[4.5, 4.5]]}\nphysics: {backend: grid}\n"
         "discretisation: {lattice: " +
         lattice + ", cells: [9, 9]}\nmacro_states: {uniform: [1, 1]}\n";
}

}  // namespace

TEST_CASE("grid world: moves go to the neighbour in the action's direction", "[world][grid]") {
  for (const std::string lattice : {"square8", "square4"}) {
    const auto layout = test::layout_from(grid(lattice));
    world::GridWorld env(layout, 100);
    for (int a = 0; a < layout->lattice().num_actions(); ++a) {
      const auto o = env.reset(1);
      const auto r = env.step(a);
      CHECK(r.observation.cell == layout->lattice().neighbour(o.cell, a));
      CHECK(r.tau == 1.0);
      CHECK(r.discount == layout->gamma());
      CHECK(r.reward == -1.0);
    }
  }
}

TEST_CASE("grid world: hex6 moves", "[world][grid][hex]") {
  const auto layout = test::layout_from(
      "name: h\nworld: {bounds: [0, 0, 10, 10]}\ngoal: {rect: [0, 9, 1, 10]}\nstart: {points: [[5.2, 5.0]]}\n"
      "physics: {backend: grid}\ndiscretisation: {lattice: hex6, cells: [10, 12]}\nmacro_states: {uniform: "
      "[1, 1]}\n");
  world::GridWorld env(layout, 100);
  for (int a = 0; a < 6; ++a) {
    const auto o = env.reset(1);
    const auto r = env.step(a);
    REQUIRE(layout->lattice().neighbour(o.cell, a) >= 0);
    CHECK(r.observation.cell == layout->lattice().neighbour(o.cell, a));
    const Vec2 moved = (r.observation.position - o.position).normalized();
    CHECK(moved.dot(layout->lattice().action_direction(a)) == Approx(1.0));
  }
}

TEST_CASE("grid world: a wall blocks and counts as a collision, so does a diagonal past its corner",
          "[world][grid]") {
  const auto layout = test::layout_from(grid("square8", ""), {"start.points=[[4.5, 5.5]]"});
  world::GridWorld env(layout, 100);
  const auto o = env.reset(1);
  auto r = env.step(2);  // N into the wall cell (4, 6)
  CHECK(r.collided);
  CHECK(r.observation.cell == o.cell);
  env.reset(1);
  const auto moved = env.step(0);  // E to (5, 5)
  CHECK_FALSE(moved.collided);
  r = env.step(3);  // NW from (5, 5) to (4, 6) is the wall itself
  CHECK(r.collided);
  env.reset(1);
  (void)env.step(0);                // (5, 5)
  (void)env.step(2);                // N to (5, 6), beside the wall
  const auto corner = env.step(3);  // NW to (4, 7): passes the wall's corner: (4, 6) is a wall
  CHECK(corner.collided);
  CHECK(corner.observation.cell == layout->lattice().index(5, 6));
}

TEST_CASE("grid world: slip replaces the direction by one of the others uniformly",
          "[world][grid][statistics]") {
  // slip 0.3 on square8: the intended move with probability 0.7, each of the 7 others with 0.3 / 7 = 0.0429.
  // N = 100,000 draws: the standard deviation of a frequency is sqrt(p (1 - p) / N) = 0.00145 for p = 0.7 and
  // 0.00064 for p = 0.0429; the bounds below are 5 standard deviations, so a correct sampler fails them with
  // probability below 1e-5 (and the seed is fixed).
  const auto layout = test::layout_from(grid("square8"), {"physics.slip=0.3", "experiment.max_steps=1"});
  world::GridWorld env(layout, 1);
  const auto& lattice = layout->lattice();
  std::vector<int> counts(8, 0);
  const int n = 100'000;
  env.reset(2024);
  for (int i = 0; i < n; ++i) {
    const auto o = env.reset();
    const auto r = env.step(0);
    for (int a = 0; a < 8; ++a) counts[a] += lattice.neighbour(o.cell, a) == r.observation.cell ? 1 : 0;
  }
  CHECK(std::abs(counts[0] / double(n) - 0.7) < 5 * 0.00145);
  for (int a = 1; a < 8; ++a) CHECK(std::abs(counts[a] / double(n) - 0.3 / 7) < 5 * 0.00064);
}

TEST_CASE("grid world: patches cost per step, on entry, and a cliff resets to start", "[world][grid]") {
  const auto layout = test::layout_from(grid("square8", R"(  ground:
    patches:
      - {name: mud, rect: [5, 4, 6, 5], cost_rate: 2.0, entry_cost: 3.0}
      - {name: cliff, rect: [3, 4, 4, 5], entry_cost: 100.0, reset_to_start: true}
)"),
                                        {"learning.gamma=0.5"});
  world::GridWorld env(layout, 100);
  env.reset(1);
  auto r = env.step(0);  // E into the mud: one step of floor time, then the entry cost discounted by gamma
  CHECK(r.reward == Approx(-1.0 - 3.0 * 0.5));
  r = env.step(4);  // W out of the mud: the mud's time cost
  CHECK(r.reward == Approx(-3.0));
  r = env.step(4);  // W into the cliff: back to start
  CHECK(r.restarted);
  CHECK(r.reward == Approx(-1.0 - 100.0 * 0.5));
  CHECK(r.observation.position.isApprox(Vec2(4.5, 4.5)));
}
