#include "cfq/learning/planner.hpp"

#include <algorithm>

#include "cfq/learning/fixed_policy.hpp"
#include "cfq/learning/lattice_planner.hpp"

namespace cfq::learning {

std::vector<int> routed_goal_cells(const world::Layout& layout) {
  std::vector<int> roomy;
  for (const int goal : layout.goal_cells()) {
    if (layout.has_room_for_robot(layout.lattice().centre(goal))) roomy.push_back(goal);
  }
  return roomy.empty() ? layout.goal_cells() : roomy;
}

std::vector<char> routable_cells(const world::Layout& layout) {
  const auto& lattice = layout.lattice();
  const double margin = 0.5 * lattice.step_length();
  std::vector<char> usable(lattice.num_cells(), 0);
  for (int cell = 0; cell < lattice.num_cells(); ++cell) {
    usable[cell] = layout.free_space().is_free(cell) && !layout.is_goal_cell(cell) &&
                   layout.has_room_for_robot(lattice.centre(cell), margin);
  }
  for (const int goal : routed_goal_cells(layout)) usable[goal] = 1;
  return usable;
}

namespace {

// The distance to the goal (m) over routable cells, -1 where none.
std::vector<double> distances_to_goal(const world::Layout& layout) {
  return layout.free_space().path_lengths(layout.lattice(), routed_goal_cells(layout),
                                          routable_cells(layout));
}

std::vector<char> routed_cells(const std::vector<double>& distance) {
  std::vector<char> routed(distance.size(), 0);
  for (std::size_t cell = 0; cell < distance.size(); ++cell) routed[cell] = distance[cell] >= 0.0 ? 1 : 0;
  return routed;
}

}  // namespace

Planner::Planner(std::shared_ptr<const world::Layout> layout, int lookahead)
    : layout_(std::move(layout)),
      lookahead_(lookahead),
      distance_(distances_to_goal(*layout_)),
      escape_(*layout_, routed_cells(distance_)),
      targets_(distance_.size(), unknown_target) {}

int Planner::next_cell(int cell) const {
  const auto& free_space = layout_->free_space();
  int best = -1;
  for (int a = 0; a < free_space.num_actions(); ++a) {
    const int next = free_space.move_target(cell, a);
    if (next < 0 || distance_[next] < 0.0) continue;
    if (best < 0 || distance_[next] < distance_[best]) best = next;
  }
  return best;
}

int Planner::action_at(const world::Observation& observation) const {
  const auto& lattice = layout_->lattice();
  int cell = observation.cell;
  // In a goal cell but not yet in the goal (on its very edge: the cell's centre on the border), on to the
  // middle of the goal cells; aiming at this cell's centre would hold the robot on the border.
  if (layout_->is_goal_cell(cell)) return best_aligned(cell, layout_->goal_middle() - observation.position);
  const int target = target_of(cell);
  if (target < 0) return std::max(escape_.action(cell), 0);  // no route: out along the escape, if any
  return best_aligned(cell, lattice.centre(target) - observation.position);
}

int Planner::target_of(int cell) const {
  int& known = targets_[static_cast<std::size_t>(cell)];
  if (known != unknown_target) return known;
  const auto& lattice = layout_->lattice();
  // Off the planned cells (pushed next to a wall), aim at the best usable neighbour first.
  int target = distance_[cell] >= 0.0 ? cell : next_cell(cell);
  for (int k = 0; k < lookahead_ && target >= 0 && distance_[target] > 0.0; ++k) {
    const int next = next_cell(target);
    if (next < 0 || distance_[next] >= distance_[target]) break;
    // Only as far as the robot sees along its way: a target round a corner (a door's jamb) would have it cut
    // the corner, the disc touching on the way (checked at every tenth of a cell).
    const world::Vec2 from = lattice.centre(cell);
    const world::Vec2 to = lattice.centre(next);
    bool clear = true;
    for (int i = 1; i < 10 * (k + 2) && clear; ++i)
      clear = layout_->has_room_for_robot(from + (to - from) * (i / (10.0 * (k + 2))));
    if (!clear) break;
    target = next;
  }
  known = target;
  return target;
}

int Planner::best_aligned(int cell, const world::Vec2& heading) const {
  // The action best aligned with the heading among those whose move from the cell lands on a planned cell (a
  // blocked move would repeat for ever on the grid world, and heads into a wall on Box2D).
  const auto& lattice = layout_->lattice();
  const auto& free_space = layout_->free_space();
  int best = -1;
  for (int a = 0; a < lattice.num_actions(); ++a) {
    const int next = free_space.move_target(cell, a);
    if (next < 0 || distance_[next] < 0.0) continue;
    if (best < 0 || lattice.action_direction(a).dot(heading) > lattice.action_direction(best).dot(heading))
      best = a;
  }
  return best < 0 ? 0 : best;
}

Learner planner_learner() {
  return {"planner", "the shortest way on the map, followed with look-ahead (learns nothing)",
          LearnerTraits{.plans = true}, [](const AgentContext& context) -> std::unique_ptr<Agent> {
            // A differential drive plans over its headings with its commands as motion primitives.
            if (context.layout->actions().differential())
              return std::make_unique<LatticePlanner>(context.layout, false);
            return std::make_unique<Planner>(context.layout);
          }};
}

}  // namespace cfq::learning
