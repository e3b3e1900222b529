#include "cfq/experiment/standing.hpp"

#include <catch2/catch.hpp>

namespace cfq {
namespace {

// A variant with one run whose final window has these means.
experiment::VariantResult variant(const std::string& name, bool plans, double success, double time,
                                  double steps, bool continuous = true) {
  experiment::VariantResult v;
  v.scenario.variant = name;
  v.learner_traits.plans = plans;
  v.backend_traits.continuous_time = continuous;
  experiment::RunRecord run;
  run.final_window.success = success;
  run.final_window.reached_goal = success > 0.0 ? 1.0 : 0.0;
  run.final_window.time = time;
  run.final_window.steps = steps;
  v.runs.push_back(run);
  return v;
}

}  // namespace

TEST_CASE("against: the optimum first, then Best-Q, then the fastest planner that reaches the goal",
          "[experiment][standing]") {
  experiment::ExperimentResult result;
  result.variants = {variant("cfq", false, 1.0, 9.0, 90.0), variant("planner", true, 1.0, 8.0, 80.0),
                     variant("planner-ground", true, 1.0, 7.5, 75.0), variant("never", true, 0.0, 1.0, 10.0)};
  // The planner that never arrives is no reference, however short its episodes at the cap.
  const auto a = experiment::against(result, 0);
  REQUIRE(a);
  CHECK(a->reference == "planner-ground");
  CHECK(a->ratio == Approx(9.0 / 7.5));
  CHECK_FALSE(experiment::against(result, 1));  // a planner stands against nothing
  result.variants[0].best_q_runs = {60.0, 120.0};
  CHECK(experiment::against(result, 0)->reference == "Best-Q");
  CHECK(experiment::against(result, 0)->ratio == Approx(1.0));
  result.variants[0].optimal_mean_steps = 72.0;
  CHECK(experiment::against(result, 0)->reference == "optimum");
  CHECK(experiment::against(result, 0)->ratio == Approx(1.25));
}

TEST_CASE("against on the grid world compares steps", "[experiment][standing]") {
  experiment::ExperimentResult result;
  result.variants = {variant("cfq", false, 1.0, 0.0, 150.0, false),
                     variant("planner", true, 1.0, 0.0, 60.0, false)};
  CHECK(experiment::against(result, 0)->ratio == Approx(2.5));
}

TEST_CASE("the winner: the learners' highest success to 0.1 %, then the shortest time",
          "[experiment][standing]") {
  experiment::ExperimentResult result;
  result.variants = {variant("slow-safe", false, 1.0, 20.0, 200.0),
                     variant("fast-touching", false, 0.9, 5.0, 50.0),
                     variant("planner", true, 1.0, 4.0, 40.0)};
  // The planner is a reference, not a contender; touching walls loses to arriving clean, however fast.
  CHECK(experiment::winner(result) == 0u);
  // 0.9996 prints as 99.9 %, below 100 %: the clean one still wins.
  result.variants[1].runs[0].final_window.success = 0.9996;
  CHECK(experiment::winner(result) == 0u);
  // 0.9991 and 0.9996 both print as 99.9 %: equal, so the faster wins.
  result.variants[0].runs[0].final_window.success = 0.9991;
  CHECK(experiment::winner(result) == 1u);
  // Among planners alone, the same rule.
  experiment::ExperimentResult planners;
  planners.variants = {variant("planner", true, 1.0, 8.0, 80.0),
                       variant("planner-ground", true, 1.0, 7.5, 75.0)};
  CHECK(experiment::winner(planners) == 1u);
  // One variant wins nothing.
  planners.variants.pop_back();
  CHECK_FALSE(experiment::winner(planners));
}

}  // namespace cfq
