// The backend registry, and what a new backend costs: the toy "mirror" backend below is its own code in this
// file and one entry composed into a registry, nothing else; the layout, the front door's checks, the
// environment factory and a learner take it as they take box2d and grid.
#include "cfq/world/backends.hpp"

#include <catch2/catch.hpp>

#include "cfq/experiment/load.hpp"
#include "cfq/experiment/request.hpp"
#include "cfq/experiment/runner.hpp"
#include "cfq/experiment/spaces.hpp"
#include "cfq/learning/make_agent.hpp"
#include "cfq/world/grid_world.hpp"
#include "support/temp_dir.hpp"

using namespace cfq;

namespace {

// The grid world with every action mirrored (east is west, north-east is south-west): a backend of its own
// that forwards to a GridWorld.
class MirrorWorld final : public world::Environment {
 public:
  MirrorWorld(std::shared_ptr<const world::Layout> layout, long long max_steps)
      : Environment(layout, max_steps), inner_(std::move(layout), max_steps) {}

 protected:
  world::Observation do_reset_at(const world::Vec2& position, double heading) override {
    return inner_.reset_at(position, heading);
  }
  world::StepResult do_step(int action, core::Random&) override {
    return inner_.step((action + num_actions() / 2) % num_actions());
  }

 private:
  world::GridWorld inner_;
};

const world::Backend mirror{"mirror",
                            "the grid world with mirrored actions (a test's toy)",
                            {.continuous_time = false,
                             .robot_extent = false,
                             .has_velocity = false,
                             .wall_bodies = false,
                             .continuous_pose = false,
                             .exact_optimum = false},
                            world::make_world<MirrorWorld>};

const char* const room = R"(name: room
world: {bounds: [0, 0, 5, 5]}
goal: {rect: [0, 4, 1, 5]}
start: {points: [[2.5, 2.5]]}
physics: {backend: mirror}
discretisation: {cells: [5, 5]}
macro_states: {uniform: [1, 1]}
experiment: {max_steps: 200}
learning: {algorithm: q}
)";

}  // namespace

TEST_CASE("the built-in registry holds box2d and grid, and names them when asked for another",
          "[world][backends]") {
  const world::BackendRegistry& builtin = world::builtin_backends();
  CHECK(builtin.names() == std::vector<std::string_view>{"box2d", "grid"});
  CHECK(builtin.find("grid").traits.exact_optimum);
  CHECK_FALSE(builtin.find("box2d").traits.exact_optimum);
  CHECK(builtin.find("box2d").traits.robot_extent);
  CHECK_THROWS_WITH(builtin.find("mirror"),
                    "physics.backend: unknown backend 'mirror' (one of box2d | grid)");
  CHECK_THROWS_WITH(builtin.with(world::grid_backend()), Catch::Contains("registered already"));
}

TEST_CASE(
    "a backend of one's own is refused by the built-in front door at its place, taken by an extended one",
    "[world][backends]") {
  test::TempDir dir;
  const auto file = dir.write("room.yaml", room);
  CHECK_THROWS_WITH(
      experiment::load_scenarios(file),
      Catch::EndsWith("room.yaml:5:20: physics.backend: expected one of box2d | grid, got 'mirror'"));
  const world::BackendRegistry backends = world::builtin_backends().with(mirror);
  const std::vector<scenario::Scenario> loaded = experiment::load_scenarios(file, {}, backends);
  const auto layout = std::make_shared<const world::Layout>(loaded.front(), backends);
  CHECK(layout->backend().name == "mirror");
  CHECK(layout->time_unit() == 1.0);  // no continuous time: one step is one time unit

  // The factory every layer calls builds the mirror world: east (action 0) moves the robot west.
  const auto environment = world::make_environment(layout);
  const world::Observation start = environment->reset(1);
  const world::StepResult moved = environment->step(0);
  CHECK(moved.observation.position.x() == Approx(start.position.x() - 1.0));

  // A learner of the registry learns on it as on any backend: Q-learning finds the goal in a few episodes.
  const auto macro_states = experiment::build_macro_states(*layout);
  const auto agent = learning::make_agent({layout, macro_states, nullptr});
  core::Random random(5);
  long long last = 0;
  for (int e = 0; e < 60; ++e) last = agent->learn_episode(*environment, random, e).steps;
  CHECK(last < 200);                                              // reached the goal before the cap
  CHECK(agent->greedy_episode(*environment, random).steps <= 6);  // the shortest way: 2 diagonal moves
}

TEST_CASE("the runner runs a backend of one's own: through the front door's spaces, or building its own",
          "[world][backends][experiment]") {
  test::TempDir dir;
  const auto file = dir.write("room.yaml", room);
  const world::BackendRegistry backends = world::builtin_backends().with(mirror);
  const experiment::LoadedRequest loaded = experiment::load_request(
      {file, {"experiment.runs=2", "experiment.block=10", "experiment.final_window=10"}, {}, {}, 60},
      backends);
  experiment::RunnerOptions options;
  options.out = dir.path() / "spaces";
  options.threads = 1;
  options.spaces = loaded.spaces;
  const experiment::ExperimentResult result = experiment::run_experiment(loaded.variants, options);
  REQUIRE(result.complete);
  REQUIRE(result.variants.front().runs.size() == 2);
  // Learnt: the last ten episodes all reach the goal, faster than the first ten.
  const experiment::RunRecord& first = result.variants.front().runs[0];
  CHECK(first.final_window.reached_goal == 1.0);
  CHECK(first.final_window.steps < first.blocks.front().means.steps);

  // Without the spaces the runner builds the layout itself, with the registry it is given (the built-in
  // one does not know the mirror backend).
  options.spaces = nullptr;
  options.out = dir.path() / "builtin";
  CHECK_THROWS_WITH(experiment::run_experiment(loaded.variants, options),
                    Catch::Contains("unknown backend 'mirror'"));
  options.backends = &backends;
  options.out = dir.path() / "own";
  const experiment::ExperimentResult own = experiment::run_experiment(loaded.variants, options);
  REQUIRE(own.complete);
  CHECK(own.variants.front().runs[0].final_window.steps ==
        result.variants.front().runs[0].final_window.steps);
}
