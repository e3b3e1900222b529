// experiment/sweep_table: what sweep.csv says of each point.
#include "cfq/experiment/sweep_table.hpp"

#include <catch2/catch.hpp>

#include "cfq/learning/learners.hpp"
#include "support/layouts.hpp"

using namespace cfq;

namespace {

// Two runs of two blocks of 10 episodes: mean steps 100 then 40, and 120 then 60.
experiment::VariantResult two_runs() {
  experiment::VariantResult v;
  v.scenario = test::scenario_from(
      "name: s\nworld: {bounds: [0, 0, 4, 4]}\ngoal: {rect: [0, 3, 1, 4]}\nvariant: cfq-16,n_min=5\n");
  v.learner_traits = learning::learner("cfq").traits;
  for (const auto& [first, second] : {std::pair{100.0, 40.0}, std::pair{120.0, 60.0}}) {
    experiment::RunRecord r;
    r.blocks.push_back({10, {10, first, first, -first, 0, 0, 1.0}});
    r.blocks.push_back({20, {10, second, second, -second, 0, 0, 1.0}});
    r.final_window = r.blocks.back().means;
    v.runs.push_back(r);
  }
  return v;
}

}  // namespace

TEST_CASE("sweep table: episodes until the mean steps fall to a factor of the optimum",
          "[experiment][sweep]") {
  auto v = two_runs();
  CHECK_FALSE(experiment::episodes_to_reach(v, 1.5));  // no optimum
  v.optimal_mean_steps = 40.0;
  CHECK(experiment::episodes_to_reach(v, 1.5) == 20);  // the second block's mean 50 <= 60
  CHECK_FALSE(experiment::episodes_to_reach(v, 1.1));  // 50 > 44: never
  experiment::ExperimentResult result;
  result.variants = {v};
  CHECK_FALSE(experiment::has_sweep(result));
  result.variants.front().scenario.sweep = {{"learning.flow.n_min", "5"}};
  CHECK(experiment::has_sweep(result));
}
