#include <catch2/catch.hpp>

#include <cmath>

#include "cfq/learning/learners.hpp"
#include "cfq/learning/q_learning.hpp"
#include "cfq/world/environment.hpp"
#include "support/layouts.hpp"

using namespace cfq;
using namespace cfq::learning;

namespace {

world::StepResult step(int next_cell, double reward, double discount, bool terminated, bool truncated) {
  world::StepResult r;
  r.observation.cell = next_cell;
  r.observation.state = next_cell;  // headings: 1, the state is the cell
  r.reward = reward;
  r.discount = discount;
  r.terminated = terminated;
  r.truncated = truncated;
  return r;
}

// Sutton and Barto's cliff walking: 4 x 12, start bottom-left, goal bottom-right, the cliff between them
// costs 100 (here 1 for the step's time + 99 on entry) and sends the agent back to the start.
const char* const cliff_walking = R"(name: cliff-walking
world:
  ascii:
    cell: 1.0
    rows: |
      ............
      ............
      ............
      SCCCCCCCCCCG
    legend: {'C': cliff}
  ground:
    patches:
      - {name: cliff, entry_cost: 99, reset_to_start: true}
physics: {backend: grid}
discretisation: {lattice: square4, cells: [12, 4]}
macro_states: {uniform: [1, 1]}
learning: {algorithm: q, gamma: 1.0, alpha: {initial: 0.5, decay: 1.0}, epsilon: {initial: 0.1, decay: 1.0}}
experiment: {max_steps: 10000}
)";

}  // namespace

TEST_CASE("Q-learning: exact arithmetic of Eq. 4 with tau of several time units", "[learning][q]") {
  QLearning agent(3, 2, Schedule("alpha", 0.5, 1.0, false), Schedule("epsilon", 0.1, 1.0, true));
  // Q(1, .) = (4, 2): the bootstrap takes the max, 4.
  agent.q()(1, 0) = 4.0;
  agent.q()(1, 1) = 2.0;
  // tau = 2.5 time units with gamma 0.9: discount 0.9^2.5.
  const double discount = std::pow(0.9, 2.5);
  agent.update(0, 1, step(1, -2.0, discount, false, false), 0.5);
  const double q1 = 0.5 * (-2.0 + discount * 4.0);
  CHECK(agent.q()(0, 1) == Approx(q1).epsilon(1e-15));
  // Truncated: still bootstraps (a time limit is not the end of the task).
  agent.update(0, 1, step(1, -1.0, 0.9, false, true), 0.5);
  const double q2 = q1 + 0.5 * (-1.0 + 0.9 * 4.0 - q1);
  CHECK(agent.q()(0, 1) == Approx(q2).epsilon(1e-15));
  // Terminated: no bootstrap.
  agent.update(0, 1, step(1, -1.0, 0.9, true, false), 0.5);
  CHECK(agent.q()(0, 1) == Approx(q2 + 0.5 * (-1.0 - q2)).epsilon(1e-15));
  CHECK(agent.q()(0, 0) == 0.0);
}

TEST_CASE("Q-learning: invalid parameters are rejected naming them", "[learning][q]") {
  CHECK_THROWS_WITH(QLearning(0, 4, Schedule("alpha", 0.3, 1.0, false), Schedule("epsilon", 0.1, 1.0, true)),
                    Catch::Contains("at least one state"));
}

TEST_CASE("Q-learning on cliff walking reproduces Sutton and Barto's Figure 6.4", "[learning][q][slow]") {
  // Mean return over episodes 100-499, averaged over 50 runs: S&B show about -50 for Q-learning with epsilon
  // 0.1 (it walks along the cliff and falls in now and then). Over 50 x 400 episodes the standard error of
  // the mean is below 1, so [-60, -40] leaves room for the figure's reading and none for a wrong algorithm
  // (SARSA-like safe paths give about -25, a broken update far below -100).
  const auto layout = test::layout_from(cliff_walking);
  double total = 0.0;
  long long counted = 0;
  bool all_optimal = true;
  for (int run = 0; run < 50; ++run) {
    const auto env = world::make_environment(layout);
    QLearning agent(layout->lattice().num_cells(), 4, Schedule("alpha", 0.5, 1.0, false),
                    Schedule("epsilon", 0.1, 1.0, true));
    core::Random random(core::derive_seed(1, "cliff", static_cast<std::uint64_t>(run)));
    for (int e = 0; e < 500; ++e) {
      const EpisodeStats stats = agent.learn_episode(*env, random, e);
      if (e >= 100) {
        total += stats.total_reward;
        ++counted;
      }
    }
    // After learning, the greedy policy is the optimal 13-step path along the cliff.
    const EpisodeStats greedy = agent.greedy_episode(*env, random);
    all_optimal = all_optimal && greedy.steps == 13 && greedy.reached_goal && greedy.total_reward == -13.0;
  }
  const double mean = total / static_cast<double>(counted);
  INFO("mean return " << mean);
  CHECK(mean >= -60.0);
  CHECK(mean <= -40.0);
  CHECK(all_optimal);
}

TEST_CASE("Q-learning with headings learns a table over cells x heading bins", "[learning][q][headings]") {
  const auto layout = test::layout_from(R"(name: headings-room
world: {bounds: [0, 0, 3, 3], ground: {friction: 0.1}}
goal: {rect: [2.5, 2.5, 3, 3]}
start: {points: [[0.45, 0.45]]}
physics: {backend: box2d}
discretisation: {cells: [10, 10], headings: 4}
macro_states: {uniform: [1, 1]}
learning: {algorithm: q}
experiment: {max_steps: 400}
)");
  const auto agent = learner("q").make({layout, nullptr, nullptr});
  const auto& q = dynamic_cast<const QLearning&>(*agent).q();
  REQUIRE(q.rows() == 10 * 10 * 5);
  const auto environment = world::make_environment(layout);
  core::Random random(7);
  for (int e = 0; e < 30; ++e) (void)agent->learn_episode(*environment, random, e);
  // Updated rows in moving bins and in the rest bin: the state saw the robot both moving and still.
  int moving = 0;
  int resting = 0;
  for (int row = 0; row < q.rows(); ++row) {
    if (q.row(row).isZero(0.0)) continue;
    (row % 5 == 4 ? resting : moving) += 1;
  }
  CHECK(moving > 20);
  CHECK(resting >= 1);
}
