#include "cfq/learning/lattice_planner.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "cfq/world/environment.hpp"
#include "support/layouts.hpp"

using namespace cfq;

namespace {

std::shared_ptr<const world::Layout> burger_house(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> overrides{"robot.preset=turtlebot3_burger", "experiment.max_steps=3000"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return test::house_layout(overrides);
}

}  // namespace

TEST_CASE("lattice planners: a TurtleBot3 burger reaches the goal of the house without touching",
          "[learning][planner][differential]") {
  const auto layout = burger_house();
  REQUIRE(layout->actions().differential());
  for (const bool ground : {false, true}) {
    learning::LatticePlanner planner(layout, ground);
    const auto env = world::make_environment(layout);
    core::Random random(11);
    // 20 starts drawn from the start region, each facing a drawn direction: every one is planned, reached
    // and collision-free (measured on 2 x 300 episodes: 100 % for both planners).
    for (int e = 0; e < 20; ++e) {
      const auto stats = planner.greedy_episode(*env, random);
      INFO((ground ? "planner-ground" : "planner")
           << ", episode " << e << ": " << stats.steps << " steps, " << stats.contacts << " contacts");
      CHECK(stats.success());
    }
  }
}

TEST_CASE("lattice planners: the ground's planner takes no arc its grip cannot hold",
          "[learning][planner][differential]") {
  // Forward commands only (no turn in place): the burger's turns at speed need v omega = 0.22 x 2.84 = 0.625
  // m/s^2, and the house's floor at mu 0.05 gives 0.49. planner-ground then has straight runs only: it
  // never takes an arc, and plans from fewer states than the plain planner, which takes the arcs.
  const auto layout = burger_house({"world.ground.friction=0.05", "robot.commands.speeds=[1]"});
  const learning::LatticePlanner ground(layout, true);
  const learning::LatticePlanner plain(layout, false);
  const auto& actions = layout->actions();
  REQUIRE(actions.size() == 3);
  const auto arc = [&](int a) { return a >= 0 && actions.turn_rate(a) != 0.0; };
  long long ground_arcs = 0;
  long long plain_arcs = 0;
  long long ground_planned = 0;
  long long plain_planned = 0;
  for (int state = 0; state < layout->num_states(); ++state) {
    const int cell = state / layout->headings().sectors();
    if (!layout->free_space().is_free(cell) || layout->is_goal_cell(cell)) continue;
    world::Observation o;
    o.cell = cell;
    o.state = state;
    o.position = layout->lattice().centre(cell);
    o.heading = layout->headings().sector_angle(state % layout->headings().sectors());
    if (std::isfinite(ground.cost_to_go(state))) {
      ++ground_planned;
      ground_arcs += arc(ground.action_at(o));
    }
    if (std::isfinite(plain.cost_to_go(state))) {
      ++plain_planned;
      plain_arcs += arc(plain.action_at(o));
    }
  }
  INFO("planned states: ground " << ground_planned << ", plain " << plain_planned);
  CHECK(ground_arcs == 0);
  CHECK(plain_arcs > 0);
  CHECK(ground_planned < plain_planned);
}

TEST_CASE("lattice planners: from a goal cell outside the goal they drive into the goal, not turn for ever",
          "[learning][planner][differential]") {
  // The goal's border passes through the centres of its last row and column of cells (0.55): those are goal
  // cells, where every sector costs 0 to go, but a robot at (0.58, 0.58) is outside the goal. Before, the
  // plan turned it in place until the step cap (slam-house with the burger: 0-1.5 % reached).
  const auto layout = test::layout_from(R"(name: corner
world: {bounds: [0, 0, 3, 3]}
goal: {rect: [0, 0, 0.55, 0.55]}
start: {points: [[2.5, 2.5]]}
robot: {preset: turtlebot3_burger}
physics: {backend: box2d}
discretisation: {cells: [30, 30]}
macro_states: {uniform: [2, 2]}
)");
  const int corner = layout->lattice().cell_of({0.58, 0.58});
  REQUIRE(layout->is_goal_cell(corner));
  for (const bool ground : {false, true}) {
    const learning::LatticePlanner planner(layout, ground);
    const auto env = world::make_environment(layout);
    world::Observation o = env->reset_at({0.58, 0.58}, 0.0);  // facing away from the goal
    bool reached = false;
    for (int k = 0; k < 100 && !reached; ++k) {
      const world::StepResult r = env->step(planner.action_at(o));
      reached = r.terminated;
      o = r.observation;
    }
    CHECK(reached);
  }
}

TEST_CASE("lattice planners: D8, with lagging motors a plan uses straight commands and full turns only",
          "[learning][planner][differential]") {
  // Five turn rates: the half-rate arcs' primitives are timed from a rate Nav2's 3.2 rad/s^2 reaches only
  // after 0.44 s. On Box2D with the motors' limit the plan leaves them out (measured on the burger's house:
  // 47.2 s, the same as with three rates, against 62.3 s when it used them); without the limit (the grip
  // alone) it plans with them.
  const auto half_rates_chosen = [](const std::shared_ptr<const world::Layout>& layout) {
    const learning::LatticePlanner planner(layout, true);
    const auto env = world::make_environment(layout);
    const double top = layout->scenario().robot.turn_rate;
    int half = 0;
    int decided = 0;
    for (int cell = 0; cell < layout->lattice().num_cells(); cell += 7) {
      if (!layout->free_space().is_free(cell) || layout->is_goal_cell(cell)) continue;
      for (const double heading : {0.0, 1.0, 2.5, -2.0}) {
        const world::Observation o = env->reset_at(layout->lattice().centre(cell), heading);
        const double rate = std::abs(layout->actions().turn_rate(planner.action_at(o)));
        half += rate > 0.0 && rate < top ? 1 : 0;
        ++decided;
      }
    }
    REQUIRE(decided > 1000);
    return half;
  };
  const auto limited = burger_house({"robot.commands.turn_rates=[-1, -0.5, 0, 0.5, 1]"});
  REQUIRE(limited->actions().size() == 9);
  REQUIRE(limited->scenario().robot.angular_acceleration > 0.0);
  CHECK(half_rates_chosen(limited) == 0);
  // It still reaches the goal without touching.
  learning::LatticePlanner planner(limited, true);
  const auto env = world::make_environment(limited);
  core::Random random(11);
  for (int e = 0; e < 5; ++e) CHECK(planner.greedy_episode(*env, random).success());
  CHECK(half_rates_chosen(burger_house(
            {"robot.commands.turn_rates=[-1, -0.5, 0, 0.5, 1]", "robot.angular_acceleration=0"})) > 0);
}
