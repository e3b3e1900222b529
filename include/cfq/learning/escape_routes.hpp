// Where the planners' margin leaves a cell without a route: they route only over cells with room for the disc
// plus half a cell (planner.hpp, routable_cells), so a start in a slot narrower than that (a 0.4 m pocket of
// a SLAM map for a 0.3 m disc) has none, and the planner would push towards the goal into a wall for the
// whole episode. The escape is the shortest way from such a cell, over cells with room for the disc alone, to
// a cell the planner has a route from; the planners follow it only where they have no route of their own.
#pragma once

#include <vector>

#include "cfq/world/layout.hpp"

namespace cfq::learning {

class EscapeRoutes {
 public:
  // `routed[cell]`: the planner has a route from `cell` (goal cells count as routed).
  EscapeRoutes(const world::Layout& layout, const std::vector<char>& routed);

  // The action from `cell` one move along its escape; -1 where the cell is routed or has no way out.
  [[nodiscard]] int action(int cell) const { return action_[cell]; }

 private:
  std::vector<int> action_;
};

}  // namespace cfq::learning
