// The planners of a differential drive (`planner` and `planner-ground` with robot.drive: differential): a
// search over (x, y, theta) with the command set as motion primitives, a state lattice in the manner of
// Nav2's Smac lattice planner. Its states are the S level's (cell, orientation sector), its edges the
// primitives (world/motion_primitives.hpp), which end where the disc would touch on the way; Dijkstra
// backwards from every sector of the goal's cells gives the time to the goal from each state, and each
// decision takes the primitive that minimises its own cost plus the time from where it ends, from the state
// the robot is in (a closed loop: the plan is looked up again at every decision).
//   planner: each primitive costs its duration, as if the ground held every arc.
//   planner-ground: the ground's grip and costs as well: an arc whose lateral acceleration |v omega| exceeds
//   mu g on the cell's ground is left out (the robot would skid off it), a primitive costs the reward's time
//   cost and the patch's cost_rate over its duration plus the entry_cost of a patch it enters, and no
//   primitive enters a reset_to_start patch.
// Both route first over cells with room for the disc and half a cell (routable_cells), then, from states
// with no such way, over every clear primitive; where the robot is in a state with no clear primitive at all
// (pressed against a wall off its cell's centre), it steers towards the neighbouring cell nearest the goal.
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "cfq/learning/agent.hpp"
#include "cfq/learning/fixed_policy.hpp"

namespace cfq::learning {

class LatticePlanner final : public FixedPolicyAgent<LatticePlanner> {
 public:
  // `ground`: planner-ground's costs and arcs, else planner's.
  LatticePlanner(std::shared_ptr<const world::Layout> layout, bool ground);

  [[nodiscard]] std::string_view name() const override { return ground_ ? "planner-ground" : "planner"; }
  [[nodiscard]] const world::Layout& layout() const { return *layout_; }
  // A cell from which facing east (sector 0) has a way to the goal.
  [[nodiscard]] bool planned(int cell) const;
  // The planned cost to the goal from an S-level state (cell, sector), infinite where none.
  [[nodiscard]] double cost_to_go(int state) const { return value_[state]; }
  [[nodiscard]] int action_at(const world::Observation& observation) const;

 private:
  // The cost of primitive `action` from `state` (infinite where this planner does not take it).
  [[nodiscard]] double edge_cost(int state, int action) const;
  // Dijkstra backwards from the goal's states over primitives into `allowed` cells.
  [[nodiscard]] std::vector<double> plan(const std::vector<char>& allowed) const;
  // The action of each state: the cheapest primitive by `value`, or -1.
  void choose(const std::vector<double>& value, std::vector<int>& best) const;
  [[nodiscard]] int steer_out(const world::Observation& observation) const;
  // The command that turns towards `point` or drives there (rotate-then-follow, DriveActions::steer).
  [[nodiscard]] int steer_towards(const world::Observation& observation, const world::Vec2& point) const;

  std::shared_ptr<const world::Layout> layout_;
  bool ground_;
  int sectors_;
  int num_actions_;
  // Per command, whether the plan may use it (D8): with limited angular acceleration on a continuous backend,
  // only straight commands and full-rate turns; a partial-rate arc's primitive is timed from a turn rate the
  // motors reach only late, so it promises more turn per cell than it gives, and a closed-loop plan over
  // such commands dithers into walls. Every command elsewhere.
  std::vector<char> planned_command_;
  std::vector<double> value_;       // cost to go per state, over routable cells where they give a way
  std::vector<int> best_;           // per state, the action to take, -1: none clear
  std::vector<double> cell_value_;  // per cell, the least cost to go over its sectors (steer_out)
};

}  // namespace cfq::learning
