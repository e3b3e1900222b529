#include "cfq/learning/ground_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "cfq/learning/fixed_policy.hpp"
#include "cfq/learning/lattice_planner.hpp"
#include "cfq/learning/planner.hpp"

namespace cfq::learning {

namespace {

constexpr double infinite = std::numeric_limits<double>::infinity();
// Path cells looked at beyond the stopping distance, and at most (a bound on the work per decision).
constexpr int max_path_cells = 120;

}  // namespace

GroundPlanner::GroundPlanner(std::shared_ptr<const world::Layout> layout, int lookahead)
    : layout_(std::move(layout)),
      lookahead_(lookahead),
      num_actions_(layout_->lattice().num_actions()),
      momentum_(layout_->backend().traits.has_velocity),
      usable_(routable_cells(*layout_)) {
  const auto& s = layout_->scenario();
  const auto& lattice = layout_->lattice();
  for (int cell = 0; cell < lattice.num_cells(); ++cell) {
    const int patch = layout_->patch_of_cell(cell);
    if (patch >= 0 && s.world.ground.patches[patch].reset_to_start) usable_[cell] = 0;
  }

  turn_sine_.assign(static_cast<std::size_t>(num_actions_ + 1) * num_actions_, 0.0);
  for (int arrival = 0; arrival < num_actions_; ++arrival) {
    for (int a = 0; a < num_actions_; ++a) {
      const double cosine =
          std::clamp(lattice.action_direction(arrival).dot(lattice.action_direction(a)), -1.0, 1.0);
      turn_sine_[arrival * num_actions_ + a] = std::sqrt(0.5 * (1.0 - cosine));  // sin(theta / 2)
    }
  }
  plan();
  std::vector<char> routed(lattice.num_cells(), 0);
  for (int cell = 0; cell < lattice.num_cells(); ++cell) {
    routed[cell] = layout_->is_goal_cell(cell) || std::isfinite(value_[index(cell, num_actions_)]) ? 1 : 0;
  }
  escape_.emplace(*layout_, routed);
}

double GroundPlanner::friction(int cell) const {
  return layout_->friction_at_patch(layout_->patch_of_cell(cell));
}

double GroundPlanner::move_cost(int cell, int arrival, int action) const {
  const auto& s = layout_->scenario();
  const auto& lattice = layout_->lattice();
  const int next = layout_->free_space().move_target(cell, action);
  if (next < 0 || !usable_[next]) return infinite;
  double time = 1.0;  // the grid world: one step
  if (momentum_) {
    const double speed = s.robot.speed;
    const double traction = std::max(friction(cell), 1e-3) * s.physics.gravity;
    time = (lattice.centre(next) - lattice.centre(cell)).norm() / speed;
    time += arrival == num_actions_ ? speed / (2.0 * traction)
                                    : 2.0 * speed * turn_sine_[arrival * num_actions_ + action] / traction;
  }
  const int patch = layout_->patch_of_cell(cell);
  const int next_patch = layout_->patch_of_cell(next);
  const auto& patches = s.world.ground.patches;
  double cost = (s.reward.time_cost + (patch < 0 ? 0.0 : patches[patch].cost_rate)) * time;
  if (next_patch >= 0 && next_patch != patch) cost += patches[next_patch].entry_cost;
  return cost;
}

void GroundPlanner::plan() {
  // Dijkstra backwards from the goal over (cell, arrival): the predecessors of (next, a) are the cells c with
  // move_target(c, a) == next, entered by any arrival. Costs are positive, so the first pop is final.
  const auto& lattice = layout_->lattice();
  const auto& free_space = layout_->free_space();
  value_.assign(static_cast<std::size_t>(lattice.num_cells()) * (num_actions_ + 1), infinite);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (const int goal : routed_goal_cells(*layout_)) {
    for (int arrival = 0; arrival <= num_actions_; ++arrival) {
      value_[index(goal, arrival)] = 0.0;
      queue.emplace(0.0, index(goal, arrival));
    }
  }
  while (!queue.empty()) {
    const auto [v, state] = queue.top();
    queue.pop();
    if (v > value_[state]) continue;
    const int next = state / (num_actions_ + 1);
    const int action = state % (num_actions_ + 1);
    if (action == num_actions_) continue;  // nothing arrives at rest
    const int cell = lattice.neighbour(next, (action + num_actions_ / 2) % num_actions_);
    if (cell < 0 || !usable_[cell] || layout_->is_goal_cell(cell) ||
        free_space.move_target(cell, action) != next)
      continue;
    for (int arrival = 0; arrival <= num_actions_; ++arrival) {
      const double candidate = v + move_cost(cell, arrival, action);
      if (candidate < value_[index(cell, arrival)]) {
        value_[index(cell, arrival)] = candidate;
        queue.emplace(candidate, index(cell, arrival));
      }
    }
  }
}

int GroundPlanner::best_action(int cell, int arrival) const {
  int best = -1;
  double best_cost = infinite;
  for (int a = 0; a < num_actions_; ++a) {
    const int next = layout_->free_space().move_target(cell, a);
    if (next < 0) continue;
    const double cost = move_cost(cell, arrival, a) + value_[index(next, a)];
    if (cost < best_cost) {
      best_cost = cost;
      best = a;
    }
  }
  return best;
}

int GroundPlanner::arrival_of(const world::Vec2& velocity) const {
  const double speed = layout_->scenario().robot.speed;
  if (!momentum_ || velocity.norm() < 0.2 * speed) return num_actions_;
  return action_towards(velocity);
}

std::vector<GroundPlanner::PathStep> GroundPlanner::path_from(const world::Observation& observation,
                                                              int arrival) const {
  const auto& s = layout_->scenario();
  const auto& lattice = layout_->lattice();
  // Far enough to see every turn the robot could still need to brake for on the slowest ground here.
  const double stopping = momentum_
                              ? s.robot.speed * s.robot.speed /
                                    (2.0 * std::max(friction(observation.cell), 1e-3) * s.physics.gravity)
                              : 0.0;
  std::vector<PathStep> path;
  int cell = observation.cell;
  double distance = 0.0;
  world::Vec2 from = observation.position;
  while (static_cast<int>(path.size()) < max_path_cells) {
    const int action = layout_->is_goal_cell(cell) ? -1 : best_action(cell, arrival);
    distance += (lattice.centre(cell) - from).norm();
    from = lattice.centre(cell);
    path.push_back({cell, action, distance});
    if (action < 0) break;
    if (static_cast<int>(path.size()) > lookahead_ && distance > stopping) break;
    cell = layout_->free_space().move_target(cell, action);
    arrival = action;
  }
  return path;
}

double GroundPlanner::turn_speed_limit(double cosine, double traction) const {
  // The fastest speed at which a turn of theta (cos theta given) is made within one lattice step: the change
  // of velocity 2 v sin(theta / 2) at traction's rate mu g during the step's time L / v, so
  // v <= sqrt(mu g L / (2 sin(theta / 2))); never below v cos theta, the speed kept along the new direction.
  const double speed = layout_->scenario().robot.speed;
  const double half_sine = std::sqrt(std::max(0.0, 0.5 * (1.0 - cosine)));
  const double kept = speed * std::max(0.0, cosine);
  if (half_sine < 1e-9) return speed;
  const double grip = std::sqrt(traction * layout_->lattice().step_length() / (2.0 * half_sine));
  return std::min(speed, std::max(kept, grip));
}

double GroundPlanner::allowed_speed(const std::vector<PathStep>& path, int arrival) const {
  const auto& s = layout_->scenario();
  const auto& lattice = layout_->lattice();
  double allowed = s.robot.speed;
  int previous = arrival;
  for (const PathStep& step : path) {
    if (step.action < 0) break;
    if (previous < num_actions_ && previous != step.action) {
      const double cosine = lattice.action_direction(previous).dot(lattice.action_direction(step.action));
      const double traction =
          std::max(std::min(friction(step.cell), friction(path.front().cell)), 1e-3) * s.physics.gravity;
      const double turn_speed = turn_speed_limit(cosine, traction);
      allowed = std::min(allowed, std::sqrt(turn_speed * turn_speed + 2.0 * traction * step.distance));
    }
    previous = step.action;
  }
  return allowed;
}

int GroundPlanner::action_towards(const world::Vec2& heading) const {
  const auto& lattice = layout_->lattice();
  int best = 0;
  for (int a = 1; a < num_actions_; ++a) {
    if (lattice.action_direction(a).dot(heading) > lattice.action_direction(best).dot(heading)) best = a;
  }
  return best;
}

int GroundPlanner::action_at(const world::Observation& observation) const {
  const auto& lattice = layout_->lattice();
  const int arrival = arrival_of(observation.velocity);
  const std::vector<PathStep> path = path_from(observation, arrival);
  if (path.front().action < 0) {
    // No route from here (a slot without the routing margin): out along the escape, if there is one.
    if (!layout_->is_goal_cell(observation.cell) && escape_->action(observation.cell) >= 0)
      return escape_->action(observation.cell);
    // In a goal cell (its centre in the goal) but not yet in the goal, as on the goal's very edge: on to the
    // middle of the goal cells (inside the goal when it is convex, as a rectangle is).
    return action_towards(layout_->goal_middle() - observation.position);
  }
  // Without momentum (the grid world) the plan is the policy.
  if (!momentum_) return path.front().action;
  const int target = path[std::min<std::size_t>(lookahead_, path.size() - 1)].cell;
  const world::Vec2 to_target = lattice.centre(target) - observation.position;
  const world::Vec2 aim = to_target.norm() > 1e-9 ? world::Vec2(to_target.normalized())
                                                  : lattice.action_direction(path.front().action);
  const auto& s = layout_->scenario();
  const double speed = s.robot.speed;
  const world::Vec2 wanted = aim * allowed_speed(path, arrival);
  // Traction pulls the velocity towards the command at mu g at most: over one lattice step's time at the
  // commanded speed, the command whose velocity comes nearest the wanted one (braking included).
  const double reach =
      std::max(friction(observation.cell), 1e-3) * s.physics.gravity * lattice.step_length() / speed;
  int best = -1;
  double best_miss = infinite;
  for (int a = 0; a < num_actions_; ++a) {
    const int next = layout_->free_space().move_target(observation.cell, a);
    if (next < 0 || !std::isfinite(value_[index(next, a)])) continue;
    const world::Vec2 command = lattice.action_direction(a) * speed;
    const world::Vec2 change = command - observation.velocity;
    const double length = change.norm();
    const world::Vec2 after =
        length <= reach ? command : world::Vec2(observation.velocity + change * (reach / length));
    const double miss = (after - wanted).norm();
    if (miss < best_miss) {
      best_miss = miss;
      best = a;
    }
  }
  return best < 0 ? path.front().action : best;
}

Learner ground_planner_learner() {
  return {"planner-ground",
          "the cheapest way over the map and the ground's friction and patch costs, tracked with braking "
          "before turns (learns nothing)",
          LearnerTraits{.plans = true}, [](const AgentContext& context) -> std::unique_ptr<Agent> {
            if (context.layout->actions().differential())
              return std::make_unique<LatticePlanner>(context.layout, true);
            return std::make_unique<GroundPlanner>(context.layout);
          }};
}

}  // namespace cfq::learning
