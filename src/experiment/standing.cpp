#include "cfq/experiment/standing.hpp"

#include <algorithm>
#include <cmath>

#include "cfq/experiment/outputs.hpp"

namespace cfq::experiment {

namespace {

// The time where it is continuous, else the steps: what "faster" means on the variant's backend.
double duration(const VariantResult& v) {
  return final_mean(v, v.backend_traits.continuous_time ? &EpisodeMeans::time : &EpisodeMeans::steps).mean;
}

// A planner reaching the goal at all is a reference; one that never does has no time to compare with.
std::optional<std::size_t> fastest_planner(const ExperimentResult& result) {
  std::optional<std::size_t> best;
  for (std::size_t k = 0; k < result.variants.size(); ++k) {
    const VariantResult& v = result.variants[k];
    if (!v.learner_traits.plans) continue;
    if (final_mean(v, &EpisodeMeans::reached_goal).mean <= 0.0) continue;
    if (!best || duration(v) < duration(result.variants[*best])) best = k;
  }
  return best;
}

}  // namespace

std::optional<Against> against(const ExperimentResult& result, std::size_t variant) {
  const VariantResult& v = result.variants.at(variant);
  const double steps = final_mean(v, &EpisodeMeans::steps).mean;
  if (v.optimal_mean_steps && *v.optimal_mean_steps > 0.0)
    return Against{steps / *v.optimal_mean_steps, "optimum"};
  if (!v.best_q_runs.empty()) {
    const double best_q = mean_and_error(v.best_q_runs).mean;
    if (best_q > 0.0) return Against{steps / best_q, "Best-Q"};
  }
  if (v.learner_traits.plans) return std::nullopt;
  const std::optional<std::size_t> planner = fastest_planner(result);
  if (!planner) return std::nullopt;
  const VariantResult& p = result.variants[*planner];
  return Against{duration(v) / duration(p), p.scenario.variant};
}

std::optional<std::size_t> winner(const ExperimentResult& result) {
  if (result.variants.size() < 2) return std::nullopt;  // nothing to win against
  bool any_learner = false;
  for (const VariantResult& v : result.variants) any_learner = any_learner || !v.learner_traits.plans;
  // Shares compared as the table prints them, to 0.1 % rounded down, so that a winner is not decided by a
  // difference nobody sees.
  const auto success = [](const VariantResult& v) {
    return std::floor(final_mean(v, &EpisodeMeans::success).mean * 1000.0 + 1e-9);
  };
  std::optional<std::size_t> best;
  for (std::size_t k = 0; k < result.variants.size(); ++k) {
    const VariantResult& v = result.variants[k];
    if (any_learner && v.learner_traits.plans) continue;
    if (!best) {
      best = k;
      continue;
    }
    const VariantResult& b = result.variants[*best];
    if (success(v) > success(b) || (success(v) == success(b) && duration(v) < duration(b))) best = k;
  }
  return best;
}

std::string winner_rule(const ExperimentResult& result) {
  const bool timed = std::any_of(result.variants.begin(), result.variants.end(),
                                 [](const VariantResult& v) { return v.backend_traits.continuous_time; });
  return std::string(
             "of the learners, the highest share of final episodes reached with no contact (to 0.1 %), "
             "then the lowest mean ") +
         (timed ? "time to the goal" : "steps to the goal");
}

}  // namespace cfq::experiment
