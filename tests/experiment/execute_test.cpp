// experiment/execute: jobs over threads or split between callers (as MPI ranks split them), and the result
// assembled from their outcomes.
#include "cfq/experiment/execute.hpp"

#include <catch2/catch.hpp>

#include "cfq/experiment/load.hpp"
#include "cfq/experiment/run_record.hpp"
#include "support/layouts.hpp"
#include "support/temp_dir.hpp"

using namespace cfq;

namespace {

// Two learners, 4 runs x 30 episodes.
const std::string room = test::small_room + R"(variants:
  - {name: cfq, learning: {algorithm: cfq}}
  - {name: coarse-q, learning: {algorithm: coarse-q}}
)";
const std::vector<std::string> longer{"experiment.runs=4", "experiment.episodes=30"};
std::vector<std::string> records(const experiment::ExperimentResult& result) {
  std::vector<std::string> texts;
  for (const auto& v : result.variants) {
    for (std::size_t r = 0; r < v.runs.size(); ++r)
      texts.push_back(experiment::record_text(v.runs[r], 0, static_cast<int>(r)));
  }
  return texts;
}

}  // namespace

TEST_CASE("jobs split between two callers give the records of one caller on two threads, byte for byte",
          "[experiment][execute]") {
  test::TempDir dir;
  const auto variants = experiment::load_scenarios(dir.write("room.yaml", room), longer);

  experiment::RunnerOptions together;
  together.out = dir.path() / "together";
  together.threads = 2;
  experiment::Plan plan = experiment::plan_experiment(variants, together);
  const auto all = experiment::execute_jobs(plan, together, [](std::size_t) { return true; });
  REQUIRE(all.size() == 8);
  for (const auto& outcome : all) CHECK(outcome.done);
  const experiment::ExperimentResult one = experiment::assemble(std::move(plan), all, 0.0);
  CHECK(one.complete);

  experiment::RunnerOptions split;
  split.out = dir.path() / "split";
  split.threads = 1;
  experiment::Plan halves = experiment::plan_experiment(variants, split);
  const auto even = experiment::execute_jobs(halves, split, [](std::size_t job) { return job % 2 == 0; });
  const auto odd = experiment::execute_jobs(halves, split, [](std::size_t job) { return job % 2 == 1; });
  // Half the outcomes alone leave the result incomplete.
  CHECK_FALSE(experiment::assemble(halves, even, 0.0).complete);
  std::vector<experiment::JobOutcome> both(even.size());
  for (std::size_t j = 0; j < both.size(); ++j) both[j] = even[j].done ? even[j] : odd[j];
  const experiment::ExperimentResult two = experiment::assemble(std::move(halves), both, 0.0);
  REQUIRE(two.complete);
  CHECK(records(two) == records(one));
  // Every run learnt something: the final window of each run is shorter than its first block.
  for (const auto& v : two.variants) {
    for (const auto& run : v.runs) CHECK(run.final_window.steps < run.blocks.front().means.steps);
  }
}

TEST_CASE("a stop before the jobs leaves them undone and the result incomplete", "[experiment][execute]") {
  test::TempDir dir;
  const auto variants = experiment::load_scenarios(dir.write("room.yaml", room), longer);
  const std::atomic<bool> stop{true};
  experiment::RunnerOptions options;
  options.out = dir.path() / "out";
  options.threads = 1;
  options.stop = &stop;
  experiment::Plan plan = experiment::plan_experiment(variants, options);
  const auto outcomes = experiment::execute_jobs(plan, options, [](std::size_t) { return true; });
  for (const auto& outcome : outcomes) CHECK_FALSE(outcome.done);
  CHECK_FALSE(experiment::assemble(std::move(plan), outcomes, 0.0).complete);
}

TEST_CASE(
    "experiment.evaluation adds greedy episodes after learning and leaves the learning record as it was",
    "[experiment][execute]") {
  test::TempDir dir;
  const std::string file = dir.write("room.yaml", room);
  const auto run_with = [&](const std::vector<std::string>& extra, const std::string& out) {
    std::vector<std::string> overrides = longer;
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    experiment::RunnerOptions options;
    options.out = dir.path() / out;
    options.threads = 2;
    experiment::Plan plan = experiment::plan_experiment(experiment::load_scenarios(file, overrides), options);
    const auto outcomes = experiment::execute_jobs(plan, options, [](std::size_t) { return true; });
    return experiment::assemble(std::move(plan), outcomes, 0.0);
  };
  const experiment::ExperimentResult plain = run_with({}, "plain");
  const experiment::ExperimentResult evaluated = run_with({"experiment.evaluation=25"}, "evaluated");
  REQUIRE(evaluated.complete);
  for (std::size_t v = 0; v < plain.variants.size(); ++v) {
    for (std::size_t r = 0; r < plain.variants[v].runs.size(); ++r) {
      const experiment::RunRecord& a = plain.variants[v].runs[r];
      const experiment::RunRecord& b = evaluated.variants[v].runs[r];
      CHECK(a.evaluation.episodes == 0);
      // Its own engine: the learning episodes are the same, byte for byte.
      CHECK(a.decisions == b.decisions);
      CHECK(a.final_window.steps == b.final_window.steps);
      CHECK(a.blocks.back().means.steps == b.blocks.back().means.steps);
      REQUIRE(b.evaluation.episodes == 25);
      // The 8 x 8 room from uniform starts: a greedy episode is at least one step and at most the cap of 300.
      CHECK(b.evaluation.steps >= 1.0);
      CHECK(b.evaluation.steps <= 300.0);
      CHECK(b.evaluation.reached_goal >= 0.0);
      CHECK(b.evaluation.reached_goal <= 1.0);
    }
  }
  // Greedy episodes of CFQ on a room this small reach the goal after 30 episodes, and explore no more than
  // the learning episodes did: on average no slower than the final window.
  for (const auto& run : evaluated.variants.front().runs) {
    CHECK(run.evaluation.reached_goal == 1.0);
    CHECK(run.evaluation.steps <= run.final_window.steps + 2.0);
  }
}
