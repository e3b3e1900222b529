#include "cfq/world/layout.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "cfq/world/pose_search.hpp"

namespace cfq::world {

Layout::Layout(scenario::Scenario scenario, const BackendRegistry& backends)
    : scenario_(std::move(scenario)),
      backend_(&backends.find(scenario_.physics.backend)),
      lattice_(discretisation::Lattice::from(scenario_)),
      headings_(scenario_.discretisation.headings, scenario_.discretisation.rest_speed,
                scenario_.robot.drive == scenario::Drive::differential),
      actions_(scenario_.robot, lattice_),
      free_space_(lattice_, scenario_.world),
      primitives_(MotionPrimitives::none()) {
  const int n = lattice_.num_cells();
  goal_cell_.assign(n, 0);
  patch_of_cell_.assign(n, -1);
  for (int cell = 0; cell < n; ++cell) {
    const Vec2 centre = lattice_.centre(cell);
    if (free_space_.is_free(cell) && scenario_.goal.contains(centre)) {
      goal_cell_[cell] = 1;
      goal_cells_.push_back(cell);
    }
    patch_of_cell_[cell] = patch_at(centre);
  }
  for (const int goal : goal_cells_)
    goal_middle_ += lattice_.centre(goal) / static_cast<double>(goal_cells_.size());
  const BackendTraits& traits = backend_->traits;
  time_unit_ = traits.continuous_time
                   ? scenario_.learning.time_unit.value_or(lattice_.step_length() / scenario_.robot.speed)
                   : 1.0;
  // The task's S: free cells from which the goal cannot be reached are closed (cfq check counts them).
  const discretisation::FreeSpace map_space = free_space_;
  map_digest_ = map_space.digest();
  free_space_ = map_space.reachable_from(goal_cells_);
  for (int cell = 0; cell < n; ++cell) {
    if (map_space.is_free(cell) && !free_space_.is_free(cell)) cut_off_cells_.push_back(cell);
  }
  reference_moves_ = free_space_.distances_to(goal_cells_);
  std::vector<char> roomy(n, 0);
  for (int cell = 0; cell < n; ++cell) {
    roomy[cell] =
        free_space_.is_free(cell) && (goal_cell_[cell] || has_room_for_robot(lattice_.centre(cell)));
  }
  // Where the pose is continuous, the reference ends where the robot's centre enters the goal, not at a goal
  // cell's centre: a cell one move from a goal cell starts at its centre's distance to the goal region. On
  // the grid world a move ends at a cell's centre.
  std::vector<int> sources = goal_cells_;
  std::vector<double> lengths(goal_cells_.size(), 0.0);
  for (const int goal : traits.continuous_pose ? goal_cells_ : std::vector<int>{}) {
    for (int a = 0; a < lattice_.num_actions(); ++a) {
      const int next = free_space_.move_target(goal, a);
      if (next < 0 || goal_cell_[next] || !roomy[next]) continue;
      sources.push_back(next);
      lengths.push_back(scenario_.goal.distance(lattice_.centre(next)));
    }
  }
  reference_length_ = free_space_.path_lengths(lattice_, sources, lengths, roomy);
  // A free cell without room (a start on the edge of room, a robot pressed into a slot) reaches the goal
  // through the nearest cell with room: its reference is the way there over free cells and on from there.
  std::vector<int> seeds;
  std::vector<double> seed_lengths;
  std::vector<char> free(n, 0);
  for (int cell = 0; cell < n; ++cell) {
    free[cell] = free_space_.is_free(cell) ? 1 : 0;
    if (reference_length_[cell] < 0.0) continue;
    seeds.push_back(cell);
    seed_lengths.push_back(reference_length_[cell]);
  }
  reference_length_ = free_space_.path_lengths(lattice_, seeds, seed_lengths, free);
  for (int cell = 0; cell < n; ++cell) {
    if (reference_moves_[cell] <= 0 || goal_cell_[cell] || !roomy[cell]) continue;
    start_cells_.push_back(cell);
  }
  if (scenario_.start.random_free && start_cells_.empty()) {
    throw std::invalid_argument(
        "no cell can start an episode: none is free, outside the goal, reaches the goal" +
        std::string(traits.robot_extent ? " and has room for the robot" : ""));
  }
  stuck_time_ = scenario_.experiment.stuck_time.value_or(0.0);
  if (!scenario_.experiment.stuck_time) {
    for (const int cell : start_cells_) stuck_time_ = std::max(stuck_time_, reference_time(cell));
    for (const Vec2& p : scenario_.start.points) {
      const int cell = lattice_.cell_of(p);
      if (cell >= 0) stuck_time_ = std::max(stuck_time_, reference_time(cell));
    }
  }
  primitives_ = MotionPrimitives(*this);
  if (actions_.differential()) differential_references();
}

void Layout::differential_references() {
  const int n = lattice_.num_cells();
  if (!backend_->traits.continuous_time) {
    pose_reference_steps_ =
        costs_to_go(*this, free_space_.usable_cells(), goal_cells_, [](int, int) { return 1.0; });
    return;
  }
  // The first move of the shortest path: the neighbour whose step plus its own reference is least.
  first_move_angle_.assign(n, std::numeric_limits<double>::quiet_NaN());
  for (int cell = 0; cell < n; ++cell) {
    if (reference_length_[cell] < 0.0 || goal_cell_[cell]) continue;
    double best = std::numeric_limits<double>::infinity();
    for (int a = 0; a < lattice_.num_actions(); ++a) {
      const int next = free_space_.move_target(cell, a);
      if (next < 0 || reference_length_[next] < 0.0) continue;
      const Vec2 step = lattice_.centre(next) - lattice_.centre(cell);
      const double length = step.norm() + reference_length_[next];
      if (length >= best) continue;
      best = length;
      first_move_angle_[cell] = std::atan2(step.y(), step.x());
    }
  }
}

double Layout::point_turn_time(double angle) const {
  double rate = 0.0;
  for (int a = 0; a < actions_.size(); ++a) rate = std::max(rate, std::abs(actions_.turn_rate(a)));
  if (rate <= 0.0) return 0.0;
  const double acceleration = scenario_.robot.angular_acceleration;
  if (acceleration <= 0.0) return angle / rate;
  // Speeding up to the top rate and slowing from it turn rate^2 / acceleration; a shorter turn never
  // reaches the top rate.
  if (angle >= rate * rate / acceleration) return angle / rate + rate / acceleration;
  return 2.0 * std::sqrt(angle / acceleration);
}

double Layout::reference_time(int cell, int state, double heading) const {
  if (!pose_reference_steps_.empty() && state >= 0 && std::isfinite(pose_reference_steps_[state]))
    return pose_reference_steps_[state];
  const double time = reference_time(cell);
  if (first_move_angle_.empty() || cell < 0 || std::isnan(first_move_angle_[cell])) return time;
  return time +
         point_turn_time(std::abs(std::remainder(first_move_angle_[cell] - heading, 2.0 * std::numbers::pi)));
}

double Layout::reference_time(int cell) const {
  if (cell < 0 || reference_length_[cell] < 0.0) return 0.0;
  if (!backend_->traits.continuous_time) return reference_moves_[cell];
  const double speed = scenario_.robot.speed;
  const double grip = friction_at_patch(patch_of_cell_[cell]) * scenario_.physics.gravity;
  return reference_length_[cell] / speed + (grip > 0.0 ? speed / (2.0 * grip) : 0.0);
}

int Layout::patch_at(const Vec2& p) const {
  const auto& patches = scenario_.world.ground.patches;
  for (int i = 0; i < static_cast<int>(patches.size()); ++i) {
    if (patches[i].contains(p)) return i;
  }
  return -1;
}

double Layout::friction_at_patch(int patch) const {
  return patch < 0 ? scenario_.world.ground.friction : scenario_.world.ground.patches[patch].friction;
}

bool Layout::has_room_for_robot(const Vec2& p, double margin) const {
  return robot_room(p, margin) >= margin;
}

double Layout::robot_room(const Vec2& p, double limit) const {
  const BackendTraits& traits = backend_->traits;
  if (!traits.robot_extent) return limit;
  const double body = scenario_.robot.radius + traits.contact_margin;
  const double clearance = scenario_.world.clearance(p, body + limit);
  return clearance >= body + limit ? limit : clearance - body;  // exactly `limit`, not body + limit - body
}

Vec2 Layout::sample_start(core::Random& random) const {
  if (!scenario_.start.random_free) {
    const auto& points = scenario_.start.points;
    return points[random.below(static_cast<std::uint32_t>(points.size()))];
  }
  return lattice_.centre(start_cells_[random.below(static_cast<std::uint32_t>(start_cells_.size()))]);
}

double Layout::sample_start_heading(core::Random& random) const {
  return actions_.differential() ? 2.0 * std::numbers::pi * random.uniform() : 0.0;
}

std::string coarse_cells_note(const Layout& layout) {
  if (!layout.backend().traits.robot_extent) return {};
  const auto& lattice = layout.lattice();
  const scenario::Rect& b = lattice.bounds();
  const double width = (b.xmax - b.xmin) / lattice.cols();
  const double height = (b.ymax - b.ymin) / lattice.rows();
  const double radius = layout.scenario().robot.radius;
  if (std::max(width, height) <= 2.0 * radius) return {};
  const auto count = [&](double extent) { return static_cast<long long>(std::ceil(extent / radius)); };
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << "discretisation.cells " << lattice.cols() << " x "
      << lattice.rows() << " gives cells of " << width << " x " << height << " m, wider than the robot ("
      << 2.0 * radius
      << " m across): a passage it fits through may be closed on the lattice; discretisation.cells: ["
      << count(b.xmax - b.xmin) << ", " << count(b.ymax - b.ymin) << "] gives cells of about its radius";
  return out.str();
}

}  // namespace cfq::world
