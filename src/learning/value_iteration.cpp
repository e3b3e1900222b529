#include "cfq/learning/value_iteration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cfq::learning {

OptimalSteps optimal_steps(const world::Layout& layout, double tolerance) {
  const auto& s = layout.scenario();
  const auto& free_space = layout.free_space();
  const auto& lattice = layout.lattice();
  const int n = lattice.num_cells();
  const int a_count = lattice.num_actions();

  std::vector<int> starts;
  if (s.start.random_free) {
    starts = layout.start_cells();
  } else {
    for (const auto& p : s.start.points) starts.push_back(lattice.cell_of(p));
  }
  const std::vector<int> distance = free_space.distances_to(layout.goal_cells());
  std::vector<int> order;
  for (int cell = 0; cell < n; ++cell) {
    if (distance[cell] > 0) order.push_back(cell);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return distance[a] < distance[b]; });

  const auto cliff = [&](int cell) {
    const int patch = layout.patch_of_cell(cell);
    return patch >= 0 && s.world.ground.patches[patch].reset_to_start;
  };
  std::vector<double> slip(n, s.physics.slip);
  for (int cell = 0; cell < n; ++cell) {
    const int patch = layout.patch_of_cell(cell);
    if (patch >= 0 && s.world.ground.patches[patch].slip) slip[cell] = *s.world.ground.patches[patch].slip;
  }

  OptimalSteps result;
  result.steps.assign(n, -1.0);
  result.policy.assign(n, -1);
  std::vector<double>& t = result.steps;
  for (const int g : layout.goal_cells()) t[g] = 0.0;
  // Start from the shortest-path distances: a lower bound, from which the sweeps rise to the fixed point.
  for (const int cell : order) t[cell] = distance[cell];
  const auto start_mean = [&] {
    double total = 0.0;
    for (const int c : starts) total += t[c];
    return total / static_cast<double>(starts.size());
  };

  std::vector<double> outcome(a_count);
  for (result.sweeps = 1; result.sweeps <= 100'000; ++result.sweeps) {
    double change = 0.0;
    const double restart = start_mean();
    for (const int cell : order) {
      double total = 0.0;
      for (int e = 0; e < a_count; ++e) {
        const int next = free_space.move_target(cell, e);
        const int landed = next < 0 ? cell : next;
        outcome[e] = cliff(landed) && !cliff(cell) ? restart : t[landed];
        total += outcome[e];
      }
      const double p = slip[cell];
      double best = std::numeric_limits<double>::infinity();
      int best_action = -1;
      for (int a = 0; a < a_count; ++a) {
        const double expected = (1.0 - p) * outcome[a] + p * (total - outcome[a]) / (a_count - 1);
        if (expected < best) {
          best = expected;
          best_action = a;
        }
      }
      const double value = 1.0 + best;
      change = std::max(change, std::abs(value - t[cell]));
      t[cell] = value;
      result.policy[cell] = best_action;
    }
    if (change <= tolerance) break;
  }
  result.mean_from_starts = start_mean();
  return result;
}

}  // namespace cfq::learning
