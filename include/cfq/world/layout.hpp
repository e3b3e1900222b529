// What every backend and learner of one scenario shares, computed once: the lattice, its free cells, the goal
// and patch of each cell, the cells an episode may start from, and the time unit of discounting.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "cfq/core/random.hpp"
#include "cfq/discretisation/free_space.hpp"
#include "cfq/discretisation/headings.hpp"
#include "cfq/discretisation/lattice.hpp"
#include "cfq/scenario/config.hpp"
#include "cfq/world/backends.hpp"
#include "cfq/world/drive_actions.hpp"
#include "cfq/world/motion_primitives.hpp"

namespace cfq::world {

using scenario::Vec2;

class Layout {
 public:
  // Throws std::invalid_argument when no cell can start an episode (for a backend with robot_extent: none
  // with room for the robot), or when `backends` has no physics.backend of the scenario.
  explicit Layout(scenario::Scenario scenario, const BackendRegistry& backends = builtin_backends());

  [[nodiscard]] const scenario::Scenario& scenario() const { return scenario_; }
  // The scenario's backend (physics.backend), resolved once: its traits and its factory.
  [[nodiscard]] const Backend& backend() const { return *backend_; }
  [[nodiscard]] const discretisation::Lattice& lattice() const { return lattice_; }
  [[nodiscard]] const discretisation::Headings& headings() const { return headings_; }
  // |S| of the learners on S: cells x heading bins (= the cells with discretisation.headings: 1).
  [[nodiscard]] int num_states() const { return lattice_.num_cells() * headings_.bins(); }
  // The S-level state of a pose: its cell and the bin of its velocity (holonomic) or orientation
  // (differential), cell-major.
  [[nodiscard]] int state_of(int cell, const Vec2& velocity, double heading = 0.0) const {
    return cell * headings_.bins() + headings_.bin(velocity, heading);
  }
  // The robot's S-level actions (world/drive_actions.hpp): the lattice's directions or a drive's commands.
  [[nodiscard]] const DriveActions& actions() const { return actions_; }
  [[nodiscard]] int num_actions() const { return actions_.size(); }
  // The states the compulsory flow is over: the cells (holonomic: the flow is positional) or the S-level
  // states (differential: where the robot can go next depends on where it faces).
  [[nodiscard]] int num_flow_states() const {
    return actions_.differential() ? num_states() : lattice_.num_cells();
  }
  // The flow state of a pose in `cell` whose S-level state is `state`.
  [[nodiscard]] int flow_state(int cell, int state) const { return actions_.differential() ? state : cell; }
  // A differential drive's moves on the lattice (world/motion_primitives.hpp); empty for a holonomic robot.
  [[nodiscard]] const MotionPrimitives& primitives() const { return primitives_; }
  // The state of a robot at rest in the cell (what a per-cell picture of a table over S shows).
  [[nodiscard]] int rest_state(int cell) const { return cell * headings_.bins() + headings_.rest_bin(); }
  // The free cells from which the goal can be reached; the others are closed as walls.
  [[nodiscard]] const discretisation::FreeSpace& free_space() const { return free_space_; }
  // Which cells of the map are walls, before the task closes any (FreeSpace::digest): the same for every task
  // in one map, so that a flow learnt for one goal serves another (Section 3) and one for another map is told
  // apart.
  [[nodiscard]] std::uint64_t map_digest() const { return map_digest_; }
  // Free cells of the map that were closed because the goal cannot be reached from them.
  [[nodiscard]] const std::vector<int>& cut_off_cells() const { return cut_off_cells_; }
  [[nodiscard]] bool is_cut_off(int cell) const {
    return std::binary_search(cut_off_cells_.begin(), cut_off_cells_.end(), cell);
  }

  [[nodiscard]] bool is_goal_cell(int cell) const { return goal_cell_[cell] != 0; }
  [[nodiscard]] const std::vector<int>& goal_cells() const { return goal_cells_; }
  // The mean of the goal cells' centres: inside the goal when it is convex (a rectangle is). Where a robot
  // stands in a goal cell but not yet in the goal (on its very edge, a cell's centre on the border), the
  // planners head there.
  [[nodiscard]] const Vec2& goal_middle() const { return goal_middle_; }
  // The patch (index into world.ground.patches) holding the cell's centre, or -1 for the floor. The first
  // listed wins.
  [[nodiscard]] int patch_of_cell(int cell) const { return patch_of_cell_[cell]; }
  // The patch holding the point, or -1; the first listed wins.
  [[nodiscard]] int patch_at(const Vec2& p) const;
  [[nodiscard]] double friction_at_patch(int patch) const;

  // Cells an episode may start from (start.random: free): free, outside the goal, from which the goal is
  // reachable, and with room for the robot's disc on a backend with robot_extent.
  [[nodiscard]] const std::vector<int>& start_cells() const { return start_cells_; }
  [[nodiscard]] Vec2 sample_start(core::Random& random) const;
  // The heading an episode starts with: a differential drive faces a uniformly drawn direction (rad, one
  // draw); a holonomic robot 0, drawing nothing.
  [[nodiscard]] double sample_start_heading(core::Random& random) const;

  // True when the robot, its centre at p, touches nothing and has `margin` (m) to spare: on a backend with
  // robot_extent, p is at least radius + the backend's contact_margin + margin from every obstacle; always on
  // one without.
  [[nodiscard]] bool has_room_for_robot(const Vec2& p, double margin = 0.0) const;
  // How far the robot, its centre at p, is from touching anything (m): the clearance less the radius and the
  // backend's contact_margin, negative in contact, at most `limit`; `limit` on a backend without
  // robot_extent.
  [[nodiscard]] double robot_room(const Vec2& p, double limit) const;

  // The reference of the navigation measures (world/episode_outcome.hpp, docs/results.md): the shortest path
  // length (m) from the cell's centre to a goal cell's, over the lattice's moves through cells with room for
  // the robot (any free cell on the grid world); -1 where there is none.
  [[nodiscard]] double reference_length(int cell) const { return reference_length_[cell]; }
  // The fewest moves from the cell to a goal cell over the free space (the measure of progress of a stuck
  // episode, defined wherever the robot can be); -1 where there is none.
  [[nodiscard]] int reference_moves(int cell) const { return reference_moves_[cell]; }
  [[nodiscard]] const int* reference_moves_data() const { return reference_moves_.data(); }
  // The reference time from the cell, at rest: on a backend with continuous time the reference length at
  // robot.speed plus the time lost accelerating to it at the grip of the cell's ground, speed / (2 mu g) (s);
  // on the grid world the fewest moves to the goal (steps). 0 where there is no reference.
  [[nodiscard]] double reference_time(int cell) const;
  // The reference time of a start, the T* of SCT, which for a differential drive depends on its heading
  // (Yokoyama et al. 2021 time a unicycle's fastest way): a holonomic robot's is the cell's; a differential
  // drive's on the grid world the fewest decisions from its S-level state `state` over the motion primitives
  // (world/pose_search.hpp: the exact optimum); with continuous time the cell's plus the point turn, from
  // rest and at the commands' top turn rate and robot.angular_acceleration, to face the shortest path's first
  // move.
  [[nodiscard]] double reference_time(int cell, int state, double heading) const;
  // experiment.stuck_time resolved: auto is the longest reference time over the start cells (in the time it
  // takes the reference to reach the goal from anywhere, a robot that got no nearer is stuck).
  [[nodiscard]] double stuck_time() const { return stuck_time_; }

  // Seconds per time unit with continuous time (auto: lattice step / speed); 1 (one step) otherwise.
  [[nodiscard]] double time_unit() const { return time_unit_; }
  [[nodiscard]] double gamma() const { return scenario_.learning.gamma; }

 private:
  // A differential drive's references (reference_time(cell, state, heading)): on the grid world the fewest
  // decisions from each pose; with continuous time the direction of each cell's first move on the way to
  // the goal.
  void differential_references();
  // Seconds to turn in place by `angle` (rad) from rest to rest.
  [[nodiscard]] double point_turn_time(double angle) const;

  scenario::Scenario scenario_;
  const Backend* backend_;
  discretisation::Lattice lattice_;
  discretisation::Headings headings_;
  DriveActions actions_;
  discretisation::FreeSpace free_space_;
  std::vector<std::uint8_t> goal_cell_;
  std::vector<int> goal_cells_;
  Vec2 goal_middle_ = Vec2::Zero();
  std::vector<int> patch_of_cell_;
  std::vector<int> start_cells_;
  std::vector<int> cut_off_cells_;  // ascending
  std::vector<double> reference_length_;
  std::vector<int> reference_moves_;          // breadth-first moves to the goal, -1 where none
  std::vector<double> pose_reference_steps_;  // per S-level state (grid world, differential), else empty
  std::vector<double> first_move_angle_;      // per cell (continuous, differential), NaN where none
  double stuck_time_ = 0.0;
  MotionPrimitives primitives_;  // last: built from the rest
  double time_unit_ = 1.0;
  std::uint64_t map_digest_ = 0;
};

// Where the robot has a body and a lattice cell is wider than the robot (its diameter): a passage the robot
// fits through may close on the lattice (a large map under the default 100 x 100 cells; issue 34). The note
// names the cells and the discretisation.cells that give cells of about the robot's radius; empty otherwise.
[[nodiscard]] std::string coarse_cells_note(const Layout& layout);

}  // namespace cfq::world
