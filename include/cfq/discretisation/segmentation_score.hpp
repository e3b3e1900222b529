// How well macro-states find a floor's rooms, scored as the room-segmentation benchmark does (Bormann et al.,
// ICRA 2016): by area, per true room the share of it covered by its best-matching macro-state (recall), and
// per macro-state the share of it inside its best-matching room (precision), each averaged.
#pragma once

#include <vector>

#include "cfq/discretisation/lattice.hpp"
#include "cfq/discretisation/macro_states.hpp"
#include "cfq/scenario/geometry.hpp"

namespace cfq::discretisation {

// True rooms as a raster in world coordinates: pixel (x, y) covers [origin.x + x r, +r) x [origin.y + y r,
// +r), row 0 at the bottom; a pixel's value is its room (0, 1, ...) or -1 (a wall, a doorway line, a speck).
struct RoomRaster {
  scenario::Vec2 origin = scenario::Vec2::Zero();
  double resolution = 0.05;
  int width = 0;
  int height = 0;
  std::vector<int> room;  // width * height
  int rooms = 0;
};

struct RoomMatch {
  int room = 0;
  double area = 0.0;  // m^2 of the room on cells that are states of some macro-state
  int best_macro_state = -1;
  double recall = 0.0;  // share of the room in its best-matching macro-state
};

struct SegmentationScore {
  std::vector<RoomMatch> rooms;
  double mean_recall = 0.0;
  double mean_precision = 0.0;  // over the macro-states that overlap a room
  int macro_states_scored = 0;
};

// The rooms of a ground-truth image as the benchmark draws them: the connected regions (4-neighbours) of
// pixels marked true in `white`, those of fewer than `min_pixels` pixels (specks) left out.
[[nodiscard]] RoomRaster rooms_of(const std::vector<std::uint8_t>& white, int width, int height,
                                  const scenario::Vec2& origin, double resolution, int min_pixels);

// Every pixel of a true room whose centre lies on a lattice cell of some macro-state is counted for that
// room and that macro-state.
[[nodiscard]] SegmentationScore score_segmentation(const Lattice& lattice, const MacroStates& macro_states,
                                                   const RoomRaster& truth);

}  // namespace cfq::discretisation
