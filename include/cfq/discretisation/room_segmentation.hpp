// Macro-states as a room segmentation of the field would find them (macro_states.auto, method `distance`):
// the paper asks for macro-states "based on the environment structure" (Section 2.3) that respect C1-C3
// (Section 2.2); real floors have rooms joined by narrow doors, corridors, walls at odd angles and clutter.
//
// Three stages, a file each:
// 1. Rooms (room_cores): the clearance of every free cell (its distance to the nearest wall) is thresholded
//    at rising levels; a region that falls apart into two or more parts that stand out (each at least a
//    square metre and rising well above the level where they part) holds that many rooms, and each part is
//    examined in turn (a hierarchical distance-transform segmentation: a door is a saddle of the clearance).
//    The cores found are grown back over the free space along shortest paths, so that the borders between
//    rooms lie in their doorways.
// 2. Pieces (piece_cuts): a room is cut by straight lines, along the lattice or the piece's own axes, while
//    it is much longer than wide and until there are as many pieces as the target; a line is cheap where few
//    moves cross it (at a reflex corner, a narrowing) and where it leaves two parts of balanced size.
// 3. Repairs (here, with the steps partition_repair shares with the rooms method): pieces with more
//    neighbours than actions, or neighbours that cannot each have an action of their own (C3), or not convex
//    (C1), are cut again; pieces under a fifth of a share are merged into a neighbour when the union stays
//    convex and fills at least `min_solidity` of its hull; the piece that holds the goal is cut along the
//    goal's bounding box where C1-C3 allow.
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

}  // namespace cfq::discretisation
