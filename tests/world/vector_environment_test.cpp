#include "cfq/world/vector_environment.hpp"

#include <catch2/catch.hpp>

#include "support/layouts.hpp"

using namespace cfq;

namespace {

std::shared_ptr<const world::Layout> grid_house(long long max_steps = 20000) {
  return test::house_layout({"physics.backend=grid", "experiment.max_steps=" + std::to_string(max_steps)});
}

// 60 steps of 6 environments with fixed pseudo-random actions: every cell visited, in order.
std::vector<int> cells_visited(int threads, world::Autoreset autoreset = world::Autoreset::next_step) {
  world::VectorEnvironment environments(grid_house(25), 6, threads, autoreset);
  world::StepBatch batch;
  environments.reset(11, batch);
  std::vector<int> cells(batch.cell);
  std::vector<int> actions(6);
  for (int step = 0; step < 60; ++step) {
    for (int i = 0; i < 6; ++i) actions[i] = (step * 7 + i * 3) % 8;
    environments.step(actions.data(), batch);
    cells.insert(cells.end(), batch.cell.begin(), batch.cell.end());
  }
  return cells;
}

}  // namespace

TEST_CASE("vector environment: refuses a step before reset and a bad action before anything moves",
          "[world][vector]") {
  world::VectorEnvironment environments(grid_house(), 3, 1);
  world::StepBatch batch;
  const std::vector<int> actions{0, 1, 2};
  CHECK_THROWS_AS(environments.step(actions.data(), batch), std::logic_error);
  environments.reset(1, batch);
  const std::vector<int> start = batch.cell;
  const std::vector<int> bad{0, 8, 1};
  CHECK_THROWS_AS(environments.step(bad.data(), batch), std::out_of_range);
  environments.step(actions.data(), batch);  // the refused step moved none: this is each one's first move
  for (int i = 0; i < 3; ++i) CHECK(batch.time[i] == 1.0);
  CHECK_THROWS_AS(world::VectorEnvironment(grid_house(), 0, 1), std::invalid_argument);
  CHECK_THROWS_AS(world::VectorEnvironment(grid_house(), world::max_vector_environments + 1, 1),
                  std::invalid_argument);
  CHECK(start.size() == 3);
}

TEST_CASE("vector environment: the same cells whatever the thread count, episodes autoreset included",
          "[world][vector]") {
  CHECK(cells_visited(1) == cells_visited(2));
  CHECK(cells_visited(1, world::Autoreset::same_step) == cells_visited(2, world::Autoreset::same_step));
}

TEST_CASE("vector environment: NEXT_STEP resets on the step after the end, SAME_STEP on the step itself",
          "[world][vector]") {
  const std::vector<int> east{0};
  for (const auto mode : {world::Autoreset::next_step, world::Autoreset::same_step}) {
    world::VectorEnvironment environments(grid_house(3), 1, 1, mode);
    world::StepBatch batch;
    environments.reset(4, batch);
    for (int i = 0; i < 2; ++i) environments.step(east.data(), batch);
    environments.step(east.data(), batch);  // the third: at the cap of 3
    CHECK(batch.truncated[0] == 1);
    if (mode == world::Autoreset::same_step) {
      CHECK(batch.reset[0] == 1);  // already the next episode's first observation
      CHECK(batch.time[0] == 0.0);
      CHECK(batch.final_cell[0] != batch.cell[0]);  // the ended episode's last cell kept beside it
      CHECK(batch.final_time[0] == 3.0);            // and its info: the step's time, tau and discount
      CHECK(batch.final_tau[0] == 1.0);
      CHECK(batch.final_discount[0] < 1.0);
      CHECK(batch.tau[0] == 0.0);  // the info beside the new observation is the new episode's first
      CHECK(batch.discount[0] == 1.0);
      CHECK(batch.reward[0] < 0.0);  // the reward and the flag stay the ended step's
      continue;
    }
    CHECK(batch.reset[0] == 0);
    CHECK(batch.time[0] == 3.0);
    environments.step(east.data(), batch);  // ignored: the new episode starts
    CHECK(batch.reset[0] == 1);
    CHECK(batch.reward[0] == 0.0);
    CHECK(batch.time[0] == 0.0);
  }
}
