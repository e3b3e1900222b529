#include <catch2/catch.hpp>

#include "cfq/learning/ground_planner.hpp"
#include "cfq/learning/planner.hpp"
#include "cfq/world/environment.hpp"
#include "support/layouts.hpp"

using namespace cfq;

namespace {

std::shared_ptr<const world::Layout> loop(const std::string& ground) {
  return std::make_shared<const world::Layout>(
      experiment::load_scenarios(test::source_dir() / ("scenarios/slippery/routes/loop-" + ground + ".yaml"))
          .front());
}

// A 10 x 5 grid room, start and goal at the ends of the bottom row; a costly patch over columns 3-6 of rows
// 0-3, so that the only way round it is the top row.
const char* const toll_room = R"(name: toll
world:
  bounds: [0, 0, 10, 5]
  ground: {patches: [{name: toll, rect: [3, 0, 7, 4], cost_rate: COST}]}
goal: {rect: [9, 0, 10, 1]}
start: {points: [[0.5, 0.5]]}
physics: {backend: grid}
discretisation: {cells: [10, 5]}
macro_states: {uniform: [1, 1]}
)";

std::string with_cost(double cost) {
  std::string yaml = toll_room;
  yaml.replace(yaml.find("COST"), 4, std::to_string(cost));
  return yaml;
}

}  // namespace

TEST_CASE("planner-ground goes round a patch whose cost_rate outweighs the detour", "[learning][planner]") {
  // Straight: 9 steps, 4 of them from patch cells (9 + 4 x 3 = 21 at cost_rate 3). Round it by the top row:
  // 4 steps up, 3 along, 4 down (a diagonal move is one step on the grid world), 11 in all.
  for (const auto& [cost, expected] : {std::pair{0.0, 9.0}, std::pair{3.0, 11.0}}) {
    const auto layout = test::layout_from(with_cost(cost));
    learning::GroundPlanner planner(layout);
    const int start = layout->lattice().cell_of({0.5, 0.5});
    const auto env = world::make_environment(layout);
    core::Random random(1);
    const auto stats = planner.greedy_episode(*env, random);
    INFO("cost_rate " << cost);
    CHECK(stats.reached_goal);
    // Its plan's cost from the start is its episode's cost: the grid world charges what it planned for.
    CHECK(planner.cost_to_go(start, layout->lattice().num_actions()) == Approx(-stats.total_reward));
    CHECK(-stats.total_reward == Approx(expected));
  }
}

TEST_CASE("planner-ground prices a turn on ice above the same turn on dry ground", "[learning][planner]") {
  const auto dry = loop("normal");
  const auto ice = loop("ice");
  const learning::GroundPlanner on_dry(dry);
  const learning::GroundPlanner on_ice(ice);
  // The bottom corridor's cell before the turn north, entered moving east (action 0).
  const int corner = dry->lattice().cell_of({8.9, 0.9});
  CHECK(on_ice.cost_to_go(corner, 0) > on_dry.cost_to_go(corner, 0) + 2.0);
  // From the start, at rest: on ice the detour over the top, about 2 s dearer than the dry short way.
  const int start = dry->lattice().cell_of({0.85, 0.85});
  const int at_rest = dry->lattice().num_actions();
  CHECK(on_ice.cost_to_go(start, at_rest) > on_dry.cost_to_go(start, at_rest) + 1.0);
  CHECK(on_ice.cost_to_go(start, at_rest) < on_dry.cost_to_go(start, at_rest) + 4.0);
}

TEST_CASE("on ice the plain planner slides into the cliff, planner-ground reaches the goal",
          "[learning][planner]") {
  const auto ice = loop("ice");
  const auto env = world::make_environment(ice);
  core::Random random(3);
  learning::Planner plain(ice);
  const auto slid = plain.greedy_episode(*env, random);
  CHECK_FALSE(slid.reached_goal);  // the cliff puts it back at the start, every time (5,000-step cap)
  learning::GroundPlanner knowing(ice);
  const auto careful = knowing.greedy_episode(*env, random);
  CHECK(careful.reached_goal);
  CHECK(careful.time < 16.0);  // the dry detour, about 13 s
  CHECK(careful.collisions <= 2);
  // On dry ground both take the short way, about 11 s.
  const auto dry = loop("normal");
  const auto dry_env = world::make_environment(dry);
  CHECK(learning::Planner(dry).greedy_episode(*dry_env, random).time < 12.5);
  CHECK(learning::GroundPlanner(dry).greedy_episode(*dry_env, random).time < 12.5);
}
