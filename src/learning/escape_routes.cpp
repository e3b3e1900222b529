#include "cfq/learning/escape_routes.hpp"

#include <queue>

namespace cfq::learning {

EscapeRoutes::EscapeRoutes(const world::Layout& layout, const std::vector<char>& routed) {
  const auto& lattice = layout.lattice();
  const auto& free_space = layout.free_space();
  const auto& s = layout.scenario();
  const int n = lattice.num_cells();
  const bool disc = layout.backend().traits.robot_extent;
  std::vector<double> distance(n, -1.0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (int cell = 0; cell < n; ++cell) {
    if (!routed[cell]) continue;
    distance[cell] = 0.0;
    queue.emplace(0.0, cell);
  }
  // Dijkstra outwards from the routed cells; moves are symmetric, so this is each cell's distance to them.
  while (!queue.empty()) {
    const auto [d, cell] = queue.top();
    queue.pop();
    if (d > distance[cell]) continue;
    for (int a = 0; a < lattice.num_actions(); ++a) {
      const int next = free_space.move_target(cell, a);
      if (next < 0 || (disc && !s.world.has_clearance(lattice.centre(next), s.robot.radius))) continue;
      const double candidate = d + (lattice.centre(next) - lattice.centre(cell)).norm();
      if (distance[next] < 0.0 || candidate < distance[next]) {
        distance[next] = candidate;
        queue.emplace(candidate, next);
      }
    }
  }
  action_.assign(n, -1);
  for (int cell = 0; cell < n; ++cell) {
    if (distance[cell] <= 0.0) continue;
    double best = distance[cell];
    for (int a = 0; a < lattice.num_actions(); ++a) {
      const int next = free_space.move_target(cell, a);
      if (next < 0 || distance[next] < 0.0 || distance[next] >= best) continue;
      best = distance[next];
      action_[cell] = a;
    }
  }
}

}  // namespace cfq::learning
