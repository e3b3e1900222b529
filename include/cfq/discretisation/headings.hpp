// The direction of motion as part of the S-level state (discretisation.headings: K). The paper's S is the
// robot's position only, so on oil no learner on S can tell a robot sliding east from one standing still.
// With K > 1 the S-level state is the pair (cell, heading bin): K sectors of the velocity's direction, the
// first centred on east and counted counter-clockwise as the lattice's actions are, plus one "at rest" bin
// for speeds below rest_speed. K = 1 is the paper's S: one bin, the state is the cell. Macro-states and the
// compulsory flow stay positional (they are per cell); C1-C3 are stated for the positional lattice.
#pragma once

#include "cfq/scenario/config.hpp"
#include "cfq/scenario/geometry.hpp"

namespace cfq::discretisation {

class Headings {
 public:
  // Throws std::invalid_argument unless 1 <= sectors <= max_sectors and rest_speed >= 0.
  Headings(int sectors, double rest_speed);

  static constexpr int max_sectors = scenario::max_headings;

  [[nodiscard]] int sectors() const { return sectors_; }
  [[nodiscard]] double rest_speed() const { return rest_speed_; }
  // Heading bins per cell: 1 for K = 1, K + 1 (the sectors and "at rest") otherwise.
  [[nodiscard]] int bins() const { return sectors_ == 1 ? 1 : sectors_ + 1; }
  // The bin of a velocity: its sector, or the rest bin (the last) below rest_speed.
  [[nodiscard]] int bin(const scenario::Vec2& velocity) const {
    return sectors_ == 1 ? 0 : moving_bin(velocity);
  }
  [[nodiscard]] int rest_bin() const { return bins() - 1; }

 private:
  [[nodiscard]] int moving_bin(const scenario::Vec2& velocity) const;

  int sectors_;
  double rest_speed_;
};

}  // namespace cfq::discretisation
