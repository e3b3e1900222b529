#include "cfq/learning/lattice_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "cfq/learning/planner.hpp"
#include "cfq/world/pose_search.hpp"

namespace cfq::learning {

namespace {

constexpr double infinite = std::numeric_limits<double>::infinity();

// D8: the commands a lattice plan may use (LatticePlanner::planned_command_).
std::vector<char> planned_commands(const world::Layout& layout) {
  const world::DriveActions& actions = layout.actions();
  const bool motors_lag =
      layout.backend().traits.continuous_time && layout.scenario().robot.angular_acceleration > 0.0;
  double top = 0.0;
  for (int a = 0; a < actions.size(); ++a) top = std::max(top, std::abs(actions.turn_rate(a)));
  std::vector<char> planned(static_cast<std::size_t>(actions.size()), 1);
  if (!motors_lag) return planned;
  for (int a = 0; a < actions.size(); ++a) {
    const double rate = std::abs(actions.turn_rate(a));
    planned[a] = rate == 0.0 || rate == top ? 1 : 0;
  }
  return planned;
}

}  // namespace

LatticePlanner::LatticePlanner(std::shared_ptr<const world::Layout> layout, bool ground)
    : layout_(std::move(layout)),
      ground_(ground),
      sectors_(layout_->headings().sectors()),
      num_actions_(layout_->num_actions()),
      planned_command_(planned_commands(*layout_)) {
  const std::vector<char> routable = routable_cells(*layout_);
  const std::vector<char> every = layout_->free_space().usable_cells();
  value_ = plan(routable);
  choose(value_, best_);
  // States with no way over roomy cells: the way over every clear primitive.
  const std::vector<double> anywhere = plan(every);
  std::vector<int> fallback;
  choose(anywhere, fallback);
  for (std::size_t s = 0; s < best_.size(); ++s) {
    if (best_[s] < 0) best_[s] = fallback[s];
  }
  cell_value_.assign(layout_->lattice().num_cells(), infinite);
  for (std::size_t s = 0; s < anywhere.size(); ++s) {
    double& v = cell_value_[s / sectors_];
    v = std::min(v, anywhere[s]);
  }
}

double LatticePlanner::edge_cost(int state, int action) const {
  const auto& s = layout_->scenario();
  const int cell = state / sectors_;
  if (!planned_command_[action]) return infinite;
  const int target = layout_->primitives().target(state, action);
  if (target < 0) return infinite;
  const int next_cell = target / sectors_;
  const double duration = layout_->primitives().duration(state % sectors_, action);
  // The grid world's decision is one step whatever the command.
  const double time = layout_->backend().traits.continuous_time ? duration : 1.0;
  if (!ground_) return time;
  const auto& patches = s.world.ground.patches;
  const int patch = layout_->patch_of_cell(cell);
  const int next_patch = layout_->patch_of_cell(next_cell);
  if (next_patch >= 0 && patches[next_patch].reset_to_start) return infinite;
  // An arc the ground cannot hold: the wheels skid sideways off it (a Box2D ground has grip; the grid none).
  if (layout_->backend().traits.has_velocity && layout_->primitives().lateral_acceleration(action) >
                                                    layout_->friction_at_patch(patch) * s.physics.gravity)
    return infinite;
  double cost = (s.reward.time_cost + (patch < 0 ? 0.0 : patches[patch].cost_rate)) * time;
  if (next_patch >= 0 && next_patch != patch) cost += patches[next_patch].entry_cost;
  return cost;
}

std::vector<double> LatticePlanner::plan(const std::vector<char>& allowed) const {
  return world::costs_to_go(*layout_, allowed, routed_goal_cells(*layout_),
                            [this](int state, int action) { return edge_cost(state, action); });
}

void LatticePlanner::choose(const std::vector<double>& value, std::vector<int>& best) const {
  const auto& primitives = layout_->primitives();
  best.assign(value.size(), -1);
  for (std::size_t s = 0; s < value.size(); ++s) {
    double best_cost = infinite;
    for (int a = 0; a < num_actions_; ++a) {
      const int t = primitives.target(static_cast<int>(s), a);
      if (t < 0) continue;
      const double cost = edge_cost(static_cast<int>(s), a) + value[t];
      if (cost < best_cost) {
        best_cost = cost;
        best[s] = a;
      }
    }
  }
}

bool LatticePlanner::planned(int cell) const {
  return !layout_->is_goal_cell(cell) && std::isfinite(value_[layout_->rest_state(cell)]);
}

int LatticePlanner::steer_out(const world::Observation& observation) const {
  // The neighbouring cell nearest the goal, and the command that turns towards it or drives there.
  const auto& free_space = layout_->free_space();
  const auto& lattice = layout_->lattice();
  int next = -1;
  for (int a = 0; a < free_space.num_actions(); ++a) {
    const int n = free_space.move_target(observation.cell, a);
    if (n >= 0 && (next < 0 || cell_value_[n] < cell_value_[next])) next = n;
  }
  if (next < 0) return 0;
  return steer_towards(observation, lattice.centre(next));
}

int LatticePlanner::steer_towards(const world::Observation& observation, const world::Vec2& point) const {
  const world::Vec2 way = point - observation.position;
  const double error =
      std::remainder(std::atan2(way.y(), way.x()) - observation.heading, 2.0 * std::numbers::pi);
  const world::DriveActions& actions = layout_->actions();
  const int steered = actions.steer(error, std::numbers::pi / sectors_);
  if (planned_command_[steered]) return steered;
  // D8: a partial-rate arc left out of the plan is left out here too; the full turn the same way instead.
  const double side = actions.turn_rate(steered) < 0.0 ? -1.0 : 1.0;
  for (int a = 0; a < actions.size(); ++a) {
    if (planned_command_[a] && actions.speed(a) == actions.speed(steered) &&
        actions.turn_rate(a) * side > 0.0)
      return a;
  }
  return steered;
}

int LatticePlanner::action_at(const world::Observation& observation) const {
  // In a goal cell outside the goal (a cell whose centre is in it, the robot on its border): every sector of
  // the cell costs 0 to go, so the plan turns in place for ever; head for the goal cells' middle instead, as
  // the disc's planners do.
  if (layout_->is_goal_cell(observation.cell)) return steer_towards(observation, layout_->goal_middle());
  const int best = best_[observation.state];
  return best >= 0 ? best : steer_out(observation);
}

}  // namespace cfq::learning
