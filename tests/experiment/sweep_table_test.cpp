// experiment/sweep_table: what sweep.csv says of each point.
#include "cfq/experiment/sweep_table.hpp"

#include <catch2/catch.hpp>

#include "support/results.hpp"

using namespace cfq;

TEST_CASE("sweep table: episodes until the mean steps fall to a factor of the optimum",
          "[experiment][sweep]") {
  auto v = test::variant_result("cfq-16,n_min=5", "cfq", {{100, 40}, {120, 60}});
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
