// The conformance suite every world backend passes (OpenSpiel's RandomSimTest in spirit).
#include <catch2/catch.hpp>

#include <cmath>
#include <thread>

#include "cfq/world/environment.hpp"
#include "cfq/world/vector_environment.hpp"
#include "support/layouts.hpp"

using namespace cfq;

namespace {

struct Trajectory {
  std::vector<double> values;
  long long terminations = 0;
  long long truncations = 0;
};

Trajectory random_walk(world::Environment& env, std::uint64_t seed, int episodes) {
  core::Random policy(seed);
  Trajectory t;
  for (int e = 0; e < episodes; ++e) {
    world::Observation o = env.reset(seed + static_cast<std::uint64_t>(e));
    while (true) {
      const world::StepResult r =
          env.step(static_cast<int>(policy.below(static_cast<std::uint32_t>(env.num_actions()))));
      for (const double v :
           {r.observation.position.x(), r.observation.position.y(), r.observation.velocity.x(),
            r.observation.velocity.y(), r.reward, r.discount, r.tau, r.observation.time}) {
        t.values.push_back(v);
      }
      o = r.observation;
      t.terminations += r.terminated;
      t.truncations += r.truncated;
      if (r.terminated || r.truncated) break;
    }
  }
  return t;
}

std::string backend_name(int i) {
  return i == 0 ? "grid" : "box2d";
}

}  // namespace

TEST_CASE("conformance: the same seed gives the identical trajectory", "[world][conformance]") {
  for (int b = 0; b < 2; ++b) {
    INFO(backend_name(b));
    const auto layout =
        test::house_layout({"physics.backend=" + backend_name(b), "experiment.max_steps=300"});
    const auto first = world::make_environment(layout);
    const auto second = world::make_environment(layout);
    const Trajectory a = random_walk(*first, 17, 3);
    const Trajectory c = random_walk(*second, 17, 3);
    REQUIRE(a.values.size() == c.values.size());
    CHECK(a.values == c.values);  // bit for bit
    // The same environment reset with the same seed repeats itself too, whatever ran before.
    CHECK(random_walk(*first, 17, 3).values == a.values);
    CHECK(random_walk(*first, 18, 3).values != a.values);
  }
}

// The grid world read an undefined cell and segfaulted after a few steps; Box2D drifted off the map.
TEST_CASE("conformance: a step before the first reset is refused, on both backends and the vector",
          "[world][conformance]") {
  for (int b = 0; b < 2; ++b) {
    INFO(backend_name(b));
    const auto layout = test::house_layout({"physics.backend=" + backend_name(b)});
    const auto env = world::make_environment(layout);
    CHECK_THROWS_AS(env->step(0), std::logic_error);
    CHECK_THROWS_WITH(env->step(0), Catch::Contains("step() before reset()"));
    env->reset(1);
    CHECK(env->step(0).observation.cell >= 0);
    CHECK_THROWS_WITH(world::VectorEnvironment(layout, world::max_vector_environments + 1, 1),
                      Catch::Contains("num_envs must be in [1, 4096], got 4097"));
    world::VectorEnvironment vector(layout, 3, 1);
    world::StepBatch batch;
    const int actions[3] = {0, 1, 2};
    CHECK_THROWS_WITH(vector.step(actions, batch), Catch::Contains("step() before reset()"));
    vector.reset(4, batch);
    vector.step(actions, batch);
    CHECK(batch.cell[0] >= 0);
  }
}

TEST_CASE("conformance: truncation exactly at the cap, never reported as termination",
          "[world][conformance]") {
  for (int b = 0; b < 2; ++b) {
    INFO(backend_name(b));
    const auto layout = test::house_layout({"physics.backend=" + backend_name(b), "experiment.max_steps=37"});
    const auto env = world::make_environment(layout);
    env->reset(5);
    // Always east from a start far from the goal (top-left): the goal cannot be reached in 37 steps.
    for (int step = 1; step <= 37; ++step) {
      const world::StepResult r = env->step(0);
      CHECK_FALSE(r.terminated);
      CHECK(r.truncated == (step == 37));
      CHECK(env->steps() == step);
    }
  }
}

TEST_CASE("conformance: terminated only in the goal, and no NaN or infinite value", "[world][conformance]") {
  for (int b = 0; b < 2; ++b) {
    INFO(backend_name(b));
    // A small room so that random walks reach the goal often.
    const auto layout = test::layout_from(
        test::open_room, {"physics.backend=" + backend_name(b), "experiment.max_steps=6000"});
    const auto env = world::make_environment(layout);
    core::Random policy(3);
    long long terminations = 0;
    for (int e = 0; e < 20; ++e) {
      env->reset(100 + static_cast<std::uint64_t>(e));
      while (true) {
        const auto r = env->step(static_cast<int>(policy.below(8)));
        for (const double v :
             {r.observation.position.x(), r.observation.position.y(), r.observation.velocity.x(),
              r.observation.velocity.y(), r.reward, r.discount, r.tau}) {
          REQUIRE(std::isfinite(v));
        }
        const bool in_goal = layout->scenario().goal.contains(r.observation.position);
        REQUIRE(r.terminated == in_goal);
        REQUIRE(r.discount > 0.0);
        REQUIRE(r.discount <= 1.0);
        if (r.terminated) ++terminations;
        if (r.terminated || r.truncated) break;
      }
    }
    CHECK(terminations >= 10);  // the suite saw real terminations
  }
}

TEST_CASE("conformance: Box2D worlds in two threads at once give the same trajectories as one by one",
          "[world][conformance][box2d]") {
  const auto layout = test::house_layout({"experiment.max_steps=400"});
  const auto walk = [&](std::uint64_t seed) {
    const auto env = world::make_environment(layout);
    return random_walk(*env, seed, 2).values;
  };
  const std::vector<double> first = walk(31);
  const std::vector<double> second = walk(32);
  std::vector<double> parallel_first;
  std::vector<double> parallel_second;
  std::thread a([&] { parallel_first = walk(31); });
  std::thread b([&] { parallel_second = walk(32); });
  a.join();
  b.join();
  CHECK(parallel_first == first);
  CHECK(parallel_second == second);
}
