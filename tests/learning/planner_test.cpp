#include <catch2/catch.hpp>

#include "cfq/learning/planner.hpp"
#include "cfq/learning/value_iteration.hpp"
#include "support/layouts.hpp"

using namespace cfq;
using cfq::scenario::Vec2;

TEST_CASE("the planner follows a shortest path on the grid world", "[learning][planner]") {
  const auto layout = test::house_layout({"physics.backend=grid"});
  learning::Planner planner(layout);
  // Its distance field is the Dijkstra distance: never shorter than the straight line to the goal.
  const auto& lattice = layout->lattice();
  for (const int c : layout->start_cells()) {
    REQUIRE(planner.distance()[c] > 0.0);
    REQUIRE(planner.distance()[c] + 1e-9 >= (lattice.centre(c) - Vec2(0.5, 9.5)).norm() - 0.75);
  }
  // Greedy episodes from the uniform starts: the optimum is 63.6 steps; the tracking controller cuts corners
  // at the lattice's 45-degree resolution, so it may take a few steps more, never fewer, and never collides.
  const auto env = world::make_environment(layout);
  core::Random random(4);
  double steps = 0.0;
  long long collisions = 0;
  for (int e = 0; e < 300; ++e) {
    const auto stats = planner.greedy_episode(*env, random);
    REQUIRE(stats.reached_goal);
    steps += static_cast<double>(stats.steps) / 300.0;
    collisions += stats.collisions;
  }
  const double optimum = learning::optimal_steps(*layout).mean_from_starts;
  INFO("planner " << steps << " optimum " << optimum);
  CHECK(steps >= optimum - 3.0);  // 300 starts: the sample mean is within a few steps of the population's
  CHECK(steps <= 1.10 * optimum);
  CHECK(collisions == 0);
}

TEST_CASE("the planner reaches the goal on Box2D over normal ground", "[learning][planner]") {
  const auto layout = test::house_layout({"experiment.max_steps=3000"});
  learning::Planner planner(layout);
  const auto env = world::make_environment(layout);
  core::Random random(5);
  for (int e = 0; e < 10; ++e) {
    const auto stats = planner.greedy_episode(*env, random);
    CHECK(stats.reached_goal);
    CHECK(stats.collisions <= 2);
  }
}
