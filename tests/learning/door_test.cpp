// CFQ through a doorway (docs/algorithms.md, readings R3 and R8-R11): two rooms joined by one 0.8 m door, on
// both backends; after learning, the greedy policy reaches the goal from every start cell.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "cfq/experiment/spaces.hpp"
#include "cfq/learning/flow_learning.hpp"
#include "cfq/learning/make_agent.hpp"
#include "support/layouts.hpp"

using namespace cfq;

namespace {

// Two 3 m x 3 m rooms, the wall between them 0.2 m thick with a 0.8 m door; the goal in the far corner of the
// right room.
const char* const two_rooms = R"(name: two-rooms
seed: 4
world:
  bounds: [0.0, 0.0, 6.2, 3.0]
  walls:
    - rect: [3.0, 0.0, 3.2, 1.1]
    - rect: [3.0, 1.9, 3.2, 3.0]
goal: {rect: [5.4, 2.2, 6.2, 3.0]}
start: {random: free}
macro_states: {auto: {target: 4}}
learning: {algorithm: cfq}
experiment: {episodes: 300, max_steps: 1000}
)";

// The readings of Table 1 as the project had them before: Table 1's release test, mode 2 ended on leaving
// R_TF, the new macro action as pi_TF's direction on entry, the safe pi_TF, any action after a transition.
const std::vector<std::string> earlier_readings{
    "learning.cfq.release=table1", "learning.cfq.flow_exit=region", "learning.cfq.entry_direction=action",
    "learning.cfq.pi_tf=safe", "learning.cfq.entry_choice=any"};

// An environment that starts each episode at the next of a list of positions.
class FixedStarts final : public world::Environment {
 public:
  FixedStarts(std::unique_ptr<world::Environment> inner, std::vector<world::Vec2> starts)
      : Environment(inner->shared_layout(), inner->max_steps()),
        inner_(std::move(inner)),
        starts_(std::move(starts)) {}

 protected:
  world::Observation do_reset(core::Random&) override {
    return inner_->reset_at(starts_[next_++ % starts_.size()]);
  }
  world::Observation do_reset_at(const world::Vec2& position, double heading) override {
    return inner_->reset_at(position, heading);
  }
  world::StepResult do_step(int action, core::Random&) override { return inner_->step(action); }

 private:
  std::unique_ptr<world::Environment> inner_;
  std::vector<world::Vec2> starts_;
  std::size_t next_ = 0;
};

struct Outcome {
  int starts = 0;
  int reached = 0;
  int succeeded = 0;  // reached without touching anything
};

// Learns the scenario's episodes, then runs the greedy policy once from every `stride`-th start cell (an
// episode that does not reach the goal ends at the cap of 1,000 decisions; the way is some 30).
Outcome greedy_from_every_start(const std::vector<std::string>& overrides, std::size_t stride = 1) {
  const auto layout = test::layout_from(two_rooms, overrides);
  const auto macro_states = experiment::build_macro_states(*layout);
  core::Random flow_random(1);
  const auto flow =
      std::make_shared<const learning::CompulsoryFlow>(learning::make_flow(layout, flow_random));
  const auto agent = learning::make_agent({layout, macro_states, flow});
  const auto environment = world::make_environment(layout);
  core::Random random(7);
  for (long long e = 0; e < layout->scenario().experiment.episodes; ++e)
    (void)agent->learn_episode(*environment, random, e);
  std::vector<world::Vec2> starts;
  for (std::size_t i = 0; i < layout->start_cells().size(); i += stride)
    starts.push_back(layout->lattice().centre(layout->start_cells()[i]));
  FixedStarts fixed(world::make_environment(layout), starts);
  Outcome outcome;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    ++outcome.starts;
    const learning::EpisodeStats episode = agent->greedy_episode(fixed, random);
    outcome.reached += episode.reached_goal ? 1 : 0;
    outcome.succeeded += episode.success() ? 1 : 0;
  }
  return outcome;
}

// After learning the greedy policy reaches the goal from every start; with the earlier readings it does not
// (the flow carries the robot past the door: measured, half the starts), tried from every `stride`-th start.
void expect_doors_passed(const std::vector<std::string>& backend, std::size_t starts_at_least,
                         std::size_t stride) {
  const Outcome now = greedy_from_every_start(backend);
  INFO("reached " << now.reached << " of " << now.starts);
  REQUIRE(now.starts > static_cast<int>(starts_at_least));
  CHECK(now.reached == now.starts);
  std::vector<std::string> earlier = backend;
  earlier.insert(earlier.end(), earlier_readings.begin(), earlier_readings.end());
  const Outcome before = greedy_from_every_start(earlier, stride);
  INFO("earlier readings reached " << before.reached << " of " << before.starts);
  CHECK(before.reached < before.starts * 9 / 10);
}

}  // namespace

TEST_CASE("CFQ passes a 0.8 m door on the grid world: the greedy policy reaches the goal from every start",
          "[learning][cfq][door]") {
  // 0.2 m cells: the door is four cells wide, all of them in R_TF.
  expect_doors_passed({"physics.backend=grid", "discretisation.cells=[31, 15]"}, 300, 3);
}

TEST_CASE("CFQ passes a 0.8 m door on the Box2D world: the greedy policy reaches the goal from every start",
          "[learning][cfq][door]") {
  // 0.1 m cells, the robot a disc of 0.15 m radius: the door leaves it 0.25 m on each side.
  expect_doors_passed({"physics.backend=box2d", "discretisation.cells=[62, 30]"}, 1000, 10);
}

TEST_CASE("CFQ passes a 0.6 m door on Box2D without touching it, from every start", "[learning][cfq][door]") {
  // Success as the navigation benchmarks count it: the goal reached with no contact (docs/results.md). The
  // door leaves the 0.3 m disc 0.15 m on each side, 0.135 m beyond Box2D's contact margin: on 0.1 m cells
  // only the door's middle two columns are cells with the flow's margin of room (F4, docs/algorithms.md).
  const Outcome now = greedy_from_every_start({"physics.backend=box2d", "discretisation.cells=[62, 30]",
                                               "world.walls=[{rect: [3.0, 0.0, 3.2, 1.2]}, "
                                               "{rect: [3.0, 1.8, 3.2, 3.0]}]"},
                                              5);
  INFO("reached " << now.reached << ", succeeded " << now.succeeded << " of " << now.starts);
  REQUIRE(now.starts > 200);
  CHECK(now.succeeded == now.starts);
}

TEST_CASE(
    "both planners pass the 0.8 m door on the Box2D world from every start, the goal's edge on cell centres",
    "[learning][planner][door]") {
  // 0.2 m cells: the goal's left and lower edges run through cell centres, so a robot can stand in a goal
  // cell (its centre in the goal) on the edge, outside the goal. Measured before: planner-ground commanded
  // action 0 there and ran back and forth across the edge until the cap; and it chose its command by the
  // direction of the velocity change alone, which on full grip overshoots every braking (39 % and 59 % of
  // the Box2D floors' episodes reached the goal, docs/maps.md). The plain planner aimed at its own goal
  // cell's centre there, which the lattice line holds it on: on the goal's edge for ever (shelf-scan: 48 % of
  // the episodes, docs/maps.md).
  for (const char* algorithm : {"planner-ground", "planner"}) {
    INFO(algorithm);
    const std::vector<std::string> box2d{
        "physics.backend=box2d", "discretisation.cells=[31, 15]", "goal.rect=[5.5, 2.1, 6.2, 3.0]",
        std::string("learning.algorithm=") + algorithm, "experiment.episodes=1"};
    const Outcome outcome = greedy_from_every_start(box2d);
    INFO("reached " << outcome.reached << ", without contact " << outcome.succeeded << " of "
                    << outcome.starts);
    REQUIRE(outcome.starts > 300);
    CHECK(outcome.succeeded == outcome.starts);
  }
}
