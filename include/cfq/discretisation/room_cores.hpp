// The distance method's first stage (room_segmentation): the rooms of a floor, every free cell in one. The
// clearance of every free cell (its distance to the nearest wall) is thresholded at rising levels; a region
// that falls apart into two or more parts that stand out (each at least a square metre and rising well above
// the level where they part) holds that many rooms, and each part is examined in turn (a hierarchical
// distance-transform segmentation: a door is a saddle of the clearance). The cores found are grown back over
// the free space along shortest paths, so that the borders between rooms lie in their doorways.
#pragma once

#include <vector>

#include "cfq/discretisation/free_space.hpp"
#include "cfq/discretisation/lattice.hpp"
#include "cfq/discretisation/pieces.hpp"

namespace cfq::discretisation {

// The clearance of every cell: the distance (m) from its centre to the nearest cell that is not free, or to
// the lattice's border, along lattice neighbours (an 8-neighbour chamfer on square lattices); 0 for walls.
[[nodiscard]] std::vector<double> clearance(const Lattice& lattice, const FreeSpace& free_space);

// The rooms, every free cell in one (cells no core reaches in one piece of their own, last).
[[nodiscard]] std::vector<Piece> find_rooms(const Lattice& lattice, const FreeSpace& free_space,
                                            PieceComponents& components);

}  // namespace cfq::discretisation
