#include "cfq/world/drive_actions.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace cfq::world {

DriveActions::DriveActions(const scenario::RobotConfig& robot, const discretisation::Lattice& lattice)
    : differential_(robot.drive == scenario::Drive::differential) {
  if (!differential_) {
    for (int a = 0; a < lattice.num_actions(); ++a) {
      vectors_.push_back(lattice.action_direction(a));
      speeds_.push_back(robot.speed);
      turn_rates_.push_back(0.0);
      names_.emplace_back(lattice.action_name(a));
    }
    return;
  }
  for (const double v : robot.commands.speeds) {
    for (const double w : robot.commands.turn_rates) {
      if (v == 0.0 && w == 0.0) continue;  // moves nothing: no action
      // The turn weighs twice the speed, so that a command that reverses the turn is more than 90 degrees
      // from it even at full speed ((1, 2) . (1, -2) < 0): with equal weights a forward left turn and a
      // forward right turn were at exactly 90 degrees, "compatible", and on the grid world the flow and a
      // macro action handed the robot back and forth between two sectors of one cell for ever.
      vectors_.push_back(Vec2(v, 2.0 * w).normalized());
      fractions_.emplace_back(v, w);
      speeds_.push_back(v * robot.speed);
      turn_rates_.push_back(w * robot.turn_rate);
      char name[48];
      std::snprintf(name, sizeof name, "v%g/w%g", speeds_.back(), turn_rates_.back());
      names_.emplace_back(name);
    }
  }
}

Vec2 DriveActions::motion(int action) const {
  if (!differential_) return vectors_[action];
  const double v = fractions_[action].x();
  const double w = fractions_[action].y();
  // A turn in place moves nothing but the heading: it counts as a motion towards where it turns, a little
  // more than half of 90 degrees, so that a left and a right turn in place are not within 90 degrees.
  const double turn = v == 0.0 ? w * (std::numbers::pi / 4.0 + 1e-6) : w * std::numbers::pi / 8.0;
  const double angle = turn + (v < 0.0 ? std::numbers::pi : 0.0);
  return {std::cos(angle), std::sin(angle)};
}

std::string DriveActions::name(int action) const {
  return names_[action];
}

int DriveActions::steer(double heading_error, double straight_within, double rotate_beyond) const {
  const double side = heading_error < 0.0 ? -1.0 : 1.0;
  const double error = std::abs(heading_error);
  if (error > rotate_beyond) return nearest(Vec2(0.0, side));
  if (error <= straight_within) return nearest(Vec2(1.0, 0.0));
  // Forward turning at the top forward speed: the turn rate in proportion to the error, full from 90 degrees
  // on, of the commands turning that way the nearest to it (ties: the faster turn). A TurtleBot's motors take
  // 0.9 s to stop a full turn, which turns it on by 73 degrees, more than the 45 it set out to turn; with the
  // default commands (a full turn each way) the choice is the full turn whatever the error.
  const double wish = std::min(1.0, error / (std::numbers::pi / 2.0));
  double top = 0.0;
  for (const Vec2& f : fractions_) top = std::max(top, f.x());
  int best = -1;
  for (int a = 0; a < size(); ++a) {
    const double share = fractions_[a].y() * side;
    if (top <= 0.0 || fractions_[a].x() != top || share <= 0.0) continue;
    const double best_share = best < 0 ? 0.0 : fractions_[best].y() * side;
    const double gap = std::abs(share - wish);
    const double best_gap = std::abs(best_share - wish);
    if (best < 0 || gap < best_gap - 1e-12 || (gap <= best_gap + 1e-12 && share > best_share)) best = a;
  }
  return best >= 0 ? best : nearest(Vec2(1.0, side));
}

int DriveActions::nearest(const Vec2& wish) const {
  int best = 0;
  for (int a = 1; a < size(); ++a) {
    if ((fractions_[a] - wish).squaredNorm() < (fractions_[best] - wish).squaredNorm()) best = a;
  }
  return best;
}

}  // namespace cfq::world
