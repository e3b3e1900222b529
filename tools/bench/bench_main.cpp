// cfq's benchmarks (docs/performance.md): decisions per second of the grid learners beside a minimal
// hand-written Q-learning loop, the cost of a Box2D decision and substep beside a bare b2World::Step loop,
// and the scaling of the experiment runner over threads. Run: ./build/cfq_bench (or tools/bench/run.sh for
// the whole table).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include "cfq/discretisation/auto_partition.hpp"
#include "cfq/discretisation/occupancy.hpp"
#include "cfq/experiment/load.hpp"
#include "cfq/experiment/runner.hpp"
#include "cfq/experiment/spaces.hpp"
#include "cfq/learning/flow_learning.hpp"
#include "cfq/learning/make_agent.hpp"
#include "cfq/scenario/loader.hpp"
#include "cfq/world/box2d_world.hpp"
#include "cfq/world/grid_world.hpp"
#include "cfq/world/vector_environment.hpp"

namespace {

using namespace cfq;

scenario::Scenario house(const std::vector<std::string>& overrides) {
  return experiment::load_scenarios(std::filesystem::path(CFQ_SOURCE_DIR) / "scenarios/house/base.yaml",
                                    overrides)
      .front();
}

std::shared_ptr<const world::Layout> grid_house(const std::string& algorithm,
                                                const std::vector<std::string>& extra = {}) {
  std::vector<std::string> overrides = {"physics.backend=grid", "learning.algorithm=" + algorithm,
                                        "experiment.max_steps=20000"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return std::make_shared<const world::Layout>(house(overrides));
}

// A learner on the grid house: decisions per second over whole learning episodes (the paper's schedules),
// starting from a table already trained for `warm` episodes so that the episodes measured have the length
// they have mid-run.
void grid_learner(benchmark::State& state, const std::string& algorithm,
                  const std::vector<std::string>& extra = {}) {
  const auto layout = grid_house(algorithm, extra);
  const auto macro = experiment::build_macro_states(*layout);
  core::Random flow_random(1);
  std::shared_ptr<const learning::CompulsoryFlow> flow;
  if (algorithm == "cfq")
    flow = std::make_shared<const learning::CompulsoryFlow>(learning::make_flow(layout, flow_random));
  const auto agent = learning::make_agent({layout, macro, flow});
  const auto environment = world::make_environment(layout);
  core::Random random(2);
  long long episode = 0;
  for (; episode < 200; ++episode) (void)agent->learn_episode(*environment, random, episode);
  long long decisions = 0;
  for (auto _ : state) {
    const learning::EpisodeStats stats = agent->learn_episode(*environment, random, episode++);
    decisions += stats.steps;
  }
  state.counters["decisions_per_s"] =
      benchmark::Counter(static_cast<double>(decisions), benchmark::Counter::kIsRate);
  state.counters["steps_per_episode"] =
      static_cast<double>(decisions) / static_cast<double>(state.iterations());
}

void BM_GridQLearning(benchmark::State& state) {
  grid_learner(state, "q");
}
void BM_GridCoarseQ(benchmark::State& state) {
  grid_learner(state, "coarse-q");
}
void BM_GridCfq(benchmark::State& state) {
  grid_learner(state, "cfq");
}
// CFQ with R14's macro model (Box2D's default) on the same house: the value iteration after each episode.
void BM_GridCfqModel(benchmark::State& state) {
  grid_learner(state, "cfq", {"learning.cfq.planning=model"});
}

// The practical limit: tabular Q-learning written by hand over the same map and lattice (the free-space move
// table, -1 per step, the same schedules and tie-breaking), with no environment interface, no episode
// statistics.
void BM_MinimalQLoop(benchmark::State& state) {
  const auto layout = grid_house("q");
  const auto& moves = layout->free_space().move_table();
  const auto& starts = layout->start_cells();
  const int actions = layout->lattice().num_actions();
  const int cells = layout->lattice().num_cells();
  std::vector<double> q(static_cast<std::size_t>(cells) * actions, 0.0);
  std::vector<char> goal(cells, 0);
  for (const int g : layout->goal_cells()) goal[g] = 1;
  core::Random random(2);
  const double gamma = 0.99;
  long long episode = 0;
  long long decisions = 0;
  const auto run_episode = [&] {
    const double alpha = 0.3 * std::pow(0.9999, static_cast<double>(episode));
    const double epsilon = 0.2 * std::pow(0.99975, static_cast<double>(episode));
    ++episode;
    int s = starts[random.below(static_cast<std::uint32_t>(starts.size()))];
    for (int step = 0; step < 20000; ++step) {
      const double* row = &q[static_cast<std::size_t>(s) * actions];
      int a = 0;
      if (random.uniform() < epsilon) {
        a = static_cast<int>(random.below(static_cast<std::uint32_t>(actions)));
      } else {
        int ties = 1;
        for (int b = 1; b < actions; ++b) {
          if (row[b] > row[a]) {
            a = b;
            ties = 1;
          } else if (row[b] == row[a] && random.below(static_cast<std::uint32_t>(++ties)) == 0) {
            a = b;
          }
        }
      }
      const int target = moves[static_cast<std::size_t>(s) * actions + a];
      const int next = target < 0 ? s : target;
      ++decisions;
      double& value = q[static_cast<std::size_t>(s) * actions + a];
      if (goal[next]) {
        value += alpha * (-1.0 - value);
        return;
      }
      const double* next_row = &q[static_cast<std::size_t>(next) * actions];
      double best = next_row[0];
      for (int b = 1; b < actions; ++b) best = std::max(best, next_row[b]);
      value += alpha * (-1.0 + gamma * best - value);
      s = next;
    }
  };
  for (int e = 0; e < 200; ++e) run_episode();
  decisions = 0;
  for (auto _ : state) run_episode();
  state.counters["decisions_per_s"] =
      benchmark::Counter(static_cast<double>(decisions), benchmark::Counter::kIsRate);
  state.counters["steps_per_episode"] =
      static_cast<double>(decisions) / static_cast<double>(state.iterations());
}

// Box2D: one decision of the environment (a random action, until the cell changes), per decision and per
// substep.
void BM_Box2DDecision(benchmark::State& state) {
  const auto layout = std::make_shared<const world::Layout>(house({"experiment.max_steps=1000000000"}));
  world::Box2DWorld environment(layout, 1'000'000'000);
  core::Random random(3);
  environment.reset(random());
  const long long substeps_before = environment.substeps();
  for (auto _ : state) {
    const auto step = environment.step(static_cast<int>(random.below(8)));
    if (step.terminated) environment.reset(random());
  }
  const double substeps = static_cast<double>(environment.substeps() - substeps_before);
  state.counters["substeps_per_decision"] = substeps / static_cast<double>(state.iterations());
  state.counters["substeps_per_s"] = benchmark::Counter(substeps, benchmark::Counter::kIsRate);
}

// The bare physics: the same world (walls and robot), b2World::Step with the robot driven by a velocity set
// directly, no traction, no reward, no cell lookups.
void BM_Box2DBareStep(benchmark::State& state) {
  const auto layout = std::make_shared<const world::Layout>(house({"experiment.max_steps=1000000000"}));
  world::Box2DWorld environment(layout, 1'000'000'000);
  core::Random random(3);
  environment.reset(random());
  b2World& physics = environment.physics();
  b2Body* robot = physics.GetBodyList();
  while (robot != nullptr && robot->GetType() != b2_dynamicBody) robot = robot->GetNext();
  const float dt = static_cast<float>(layout->scenario().physics.dt);
  long long k = 0;
  for (auto _ : state) {
    if (k++ % 6 == 0) {
      const double angle = random.uniform() * 2.0 * 3.141592653589793;
      robot->SetLinearVelocity(
          b2Vec2(static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle))));
    }
    physics.Step(dt, 8, 3);
  }
  state.counters["substeps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The experiment runner on the grid house with 1 and 2 threads: 8 runs of 300 episodes of CFQ and Coarse Q.
void BM_RunnerThreads(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const auto variants =
      experiment::load_scenarios(std::filesystem::path(CFQ_SOURCE_DIR) / "scenarios/house.yaml",
                                 {"physics.backend=grid", "experiment.runs=8", "experiment.episodes=300",
                                  "experiment.block=50", "experiment.final_window=50"});
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("cfq-bench-threads-" + std::to_string(threads));
  for (auto _ : state) {
    experiment::RunnerOptions options;
    options.out = out;
    options.threads = threads;
    const auto result = experiment::run_experiment(variants, options);
    benchmark::DoNotOptimize(result.complete);
  }
  std::filesystem::remove_all(out);
}

}  // namespace

// The Nav2 depot on a lattice of `cols` x `rows` cells: the map-derived stages of a large map.
std::shared_ptr<const world::Layout> depot(int cols, int rows) {
  return std::make_shared<const world::Layout>(
      experiment::load_scenarios(
          std::filesystem::path(CFQ_SOURCE_DIR) / "scenarios/maps/depot.yaml",
          {"discretisation.cells=[" + std::to_string(cols) + "," + std::to_string(rows) + "]",
           "physics.backend=grid"})
          .front());
}

// macro_states.auto (rooms) on the depot: 46,508 cells (the shipped lattice) and 344,400 cells.
void BM_AutoPartition(benchmark::State& state) {
  const auto layout = depot(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(discretisation::rooms_partition(layout->lattice(), layout->free_space(), 24));
  }
  state.counters["cells"] = layout->lattice().num_cells();
}

// Which cells are walls, world.occupancy any (overlap with positive area) against centre.
void BM_Occupancy(benchmark::State& state) {
  const auto layout = depot(820, 420);
  scenario::WorldConfig world = layout->scenario().world;
  world.occupancy = state.range(0) == 0 ? scenario::OccupancyRule::any : scenario::OccupancyRule::centre;
  for (auto _ : state) benchmark::DoNotOptimize(discretisation::free_cells(layout->lattice(), world));
}

// The exact flow (Eq. 5's fixed point for the random policy) on the depot's 344,400 cells.
void BM_ExactFlowLarge(benchmark::State& state) {
  const auto layout = depot(820, 420);
  core::Random random(1);
  for (auto _ : state) benchmark::DoNotOptimize(learning::make_flow(layout, random));
}

// A vector environment of 8 Box2D houses (make_vec_env's C++ side, no Python): decisions per second over
// threads, random actions; the ceiling of what Python can get from make_vec_env (docs/python.md).
void BM_VectorEnvironment(benchmark::State& state) {
  const auto layout = std::make_shared<const world::Layout>(house({}));
  const int count = static_cast<int>(state.range(0));
  world::VectorEnvironment environments(layout, count, static_cast<int>(state.range(1)));
  world::StepBatch batch;
  environments.reset(1, batch);
  core::Random random(3);
  std::vector<int> actions(static_cast<std::size_t>(count));
  for (auto _ : state) {
    for (int& a : actions) a = static_cast<int>(random.below(8));
    environments.step(actions.data(), batch);
  }
  state.counters["decisions_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * count, benchmark::Counter::kIsRate);
}

BENCHMARK(BM_VectorEnvironment)
    ->Args({8, 1})
    ->Args({8, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(2.0);
BENCHMARK(BM_MinimalQLoop)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_GridQLearning)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_GridCoarseQ)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_GridCfq)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_GridCfqModel)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Box2DDecision)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_Box2DBareStep)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_AutoPartition)->Args({302, 154})->Args({820, 420})->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Occupancy)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ExactFlowLarge)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_RunnerThreads)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

BENCHMARK_MAIN();
