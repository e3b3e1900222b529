// experiment/plan: what each variant shares, the records already on disk, the jobs that remain.
#include "cfq/experiment/plan.hpp"

#include <catch2/catch.hpp>

#include "cfq/experiment/execute.hpp"
#include "cfq/experiment/load.hpp"
#include "support/temp_dir.hpp"

using namespace cfq;

namespace {

const char* const corridor = R"(name: corridor
world: {bounds: [0, 0, 8, 2]}
goal: {rect: [7, 0, 8, 2]}
physics: {backend: grid}
discretisation: {cells: [16, 4]}
macro_states: {uniform: [4, 1]}
experiment: {runs: 3, episodes: 20, block: 10, final_window: 10, max_steps: 400, reference: {optimal: true}}
variants:
  - {name: cfq, learning: {algorithm: cfq}}
  - {name: q, learning: {algorithm: q}}
)";

experiment::RunnerOptions options_for(const std::filesystem::path& out) {
  experiment::RunnerOptions options;
  options.out = out;
  options.threads = 1;
  return options;
}

}  // namespace

TEST_CASE("a plan: one space per variant, a flow for the learner that needs one, a job per run",
          "[experiment][plan]") {
  test::TempDir dir;
  const auto variants = experiment::load_scenarios(dir.write("corridor.yaml", corridor));
  const experiment::Plan plan = experiment::plan_experiment(variants, options_for(dir.path() / "out"));
  REQUIRE(plan.spaces.size() == 2);
  CHECK(plan.spaces[0].learner->name == "cfq");
  CHECK(plan.spaces[0].flow != nullptr);  // needs_precomputed_flow
  CHECK(plan.spaces[1].learner->name == "q");
  CHECK(plan.spaces[1].flow == nullptr);
  CHECK(plan.spaces[0].macro_states->count() == 4);
  CHECK(plan.spaces[0].fingerprint != plan.spaces[1].fingerprint);
  CHECK(plan.spaces[0].runs_dir == dir.path() / "out" / "runs" / "cfq");
  CHECK(plan.jobs.size() == 6);  // 2 variants x 3 runs, none on disk
  for (const experiment::Job& job : plan.jobs) CHECK(job.reference == -1);
  CHECK(plan.progress.runs_total == 6);
  CHECK(plan.progress.episodes_total == 6 * 20);
  // The optimum of the grid world from the uniform start: every free cell of columns 0-13 walks east.
  REQUIRE(plan.result.variants[0].optimal_mean_steps);
  CHECK(*plan.result.variants[0].optimal_mean_steps > 1.0);
  CHECK(plan.result.variants[0].free_states == 64);
  CHECK(std::filesystem::is_directory(dir.path() / "out" / "runs" / "q"));
}

TEST_CASE("a resumed plan has no job for the runs on disk, and counts them as resumed",
          "[experiment][plan]") {
  test::TempDir dir;
  const auto variants = experiment::load_scenarios(dir.write("corridor.yaml", corridor));
  const auto out = dir.path() / "out";
  {
    experiment::RunnerOptions options = options_for(out);
    const experiment::Plan plan = experiment::plan_experiment(variants, options);
    // Only the first job runs (and is persisted as it ends): the others remain.
    const auto outcomes = experiment::execute_jobs(plan, options, [](std::size_t job) { return job == 0; });
    REQUIRE(outcomes[0].done);
    CHECK_FALSE(outcomes[1].done);
  }
  {
    experiment::RunnerOptions options = options_for(out);
    options.resume = true;
    const experiment::Plan resumed = experiment::plan_experiment(variants, options);
    CHECK(resumed.jobs.size() == 5);
    CHECK(resumed.progress.runs_resumed == 1);
    CHECK(resumed.result.runs_resumed == 1);
  }
  // Without resume or force, an output that holds records is refused before anything is written.
  CHECK_THROWS_AS(experiment::plan_experiment(variants, options_for(out)), experiment::OutputExists);
}
