// What an S-level action is for the robot's drive (robot.drive). Holonomic: the lattice's directions, one per
// neighbour (the paper's A; constraint C3). Differential: the (v, omega) commands of robot.commands, every
// (speed, turn rate) pair but the one that moves nothing, in that order (speeds outer). The one place the
// layers ask how many actions there are, each one's vectors for Definition 1's inner product (the flow's
// inertia, the choices that do not turn back: vector(), or a differential drive's motion() under D5), its
// name and, for a differential drive, its command.
#pragma once

#include <string>
#include <vector>

#include "cfq/discretisation/lattice.hpp"
#include "cfq/scenario/config.hpp"

namespace cfq::world {

using scenario::Vec2;

class DriveActions {
 public:
  DriveActions(const scenario::RobotConfig& robot, const discretisation::Lattice& lattice);

  [[nodiscard]] bool differential() const { return differential_; }
  [[nodiscard]] int size() const { return static_cast<int>(vectors_.size()); }
  // A unit vector per action: holonomic, its direction in the world; differential, (v / top speed, 2 omega /
  // top turn rate) normalised, so that two commands are within 90 degrees when they neither reverse the
  // motion nor the turn (a turn in place and straight on are at 90 degrees: compatible). The flow compares a
  // differential drive's commands by these under learning.cfq.inner_product: command (D1).
  [[nodiscard]] const Vec2& vector(int action) const { return vectors_[action]; }
  // D5: the direction a differential drive's command moves the robot in, relative to its heading: turned by
  // the command's share of the top turn rate times 22.5 degrees on the move, 45 degrees and a hair for a turn
  // in place (so that reversing a turn in place is more than 90 degrees), reversed for a negative speed. As
  // all of a sector's motions turn with the heading, their inner products are the same in every sector.
  // Holonomic: vector(action).
  [[nodiscard]] Vec2 motion(int action) const;
  // The command: m/s along the heading and rad/s (holonomic: robot.speed along vector(action), 0).
  [[nodiscard]] double speed(int action) const { return speeds_[action]; }
  [[nodiscard]] double turn_rate(int action) const { return turn_rates_[action]; }
  // "E", "NE", ... on a lattice; "v0.22/w-2.84" (m/s, rad/s) for a command.
  [[nodiscard]] std::string name(int action) const;
  // A differential drive's command towards a direction `heading_error` (rad, in [-pi, pi]) from where it
  // faces, as a rotate-then-follow controller takes it (Nav2's RotationShim, angular_dist_threshold pi / 4):
  // beyond rotate_beyond, the fastest turn in place towards it; beyond straight_within, forward turning
  // towards it at the top forward speed, the turn rate in proportion to the error (full from 90 degrees; of
  // the rates the commands have that way, the nearest, ties to the faster: docs/algorithms.md, D6); else
  // straight ahead. Turns in place and straight on: the nearest command in (v / top speed, omega / top turn
  // rate).
  [[nodiscard]] int steer(double heading_error, double straight_within,
                          double rotate_beyond = rotate_threshold) const;
  static constexpr double rotate_threshold = 0.7853981633974483;  // pi / 4

 private:
  // Of the commands, the nearest to `wish` in (v / top speed, omega / top turn rate).
  [[nodiscard]] int nearest(const Vec2& wish) const;

  bool differential_;
  std::vector<Vec2> vectors_;
  std::vector<double> speeds_;
  std::vector<double> turn_rates_;
  std::vector<std::string> names_;
  std::vector<Vec2> fractions_;  // (v / top speed, omega / top turn rate) per action
};

}  // namespace cfq::world
