// Macro-states as a room segmentation of the field would find them (macro_states.auto, method `distance`):
// the paper asks for macro-states "based on the environment structure" (Section 2.3) that respect C1-C3
// (Section 2.2); real floors have rooms joined by narrow doors, corridors, walls at odd angles and clutter.
//
// 1. Rooms: the clearance of every free cell (its distance to the nearest wall) is thresholded at rising
//    levels; a region that falls apart into two or more parts that stand out (each at least a square metre
//    and rising well above the level where they part) holds that many rooms, and each part is examined in
//    turn (a hierarchical distance-transform segmentation: a door is a saddle of the clearance). The cores
//    found are grown back over the free space along shortest paths, so that the borders between rooms lie
//    in their doorways.
// 2. Pieces: a room is cut by straight lines, at any of eight orientations, while it is not convex enough
//    (its cells fill less of its convex hull than `min_solidity`), larger than its share of macro-states
//    or much longer than wide; a line is cheap where few moves cross it (at a reflex corner, a narrowing)
//    and where it leaves two parts of balanced size.
// 3. Repairs: pieces with more neighbours than actions, or neighbours that cannot each have an action of
//    their own (C3), or not convex (C1), are cut again; pieces under a fifth of a share are merged into a
//    neighbour when the union stays convex; the piece that holds the goal is cut along the goal's bounding
//    box where C1-C3 allow.
// Deterministic for a map; every free cell in one macro-state, wall cells in none.
#pragma once

#include <string>
#include <vector>

#include "cfq/discretisation/free_space.hpp"
#include "cfq/discretisation/lattice.hpp"

namespace cfq::discretisation {

// The table m(s) (free cells only; walls -1). target: about this many macro-states (the rooms are never
// merged across a doorway, so a floor with more rooms than the target gets more). Throws PartitionError
// when target < 1 or above the free cells.
[[nodiscard]] std::vector<int> distance_partition(const Lattice& lattice, const FreeSpace& free_space,
                                                  int target, const std::vector<int>& goal_cells = {});

// The clearance of every cell: the distance (m) from its centre to the nearest cell that is not free, or to
// the lattice's border, along lattice neighbours (an 8-neighbour chamfer on square lattices); 0 for walls.
[[nodiscard]] std::vector<double> clearance(const Lattice& lattice, const FreeSpace& free_space);

}  // namespace cfq::discretisation
