// Macro-states derived from the map (macro_states.auto, method `rooms`): the paper asks for a low-resolution
// discretisation "based on the environment structure" (Section 2.3) that respects C1-C3 (Section 2.2).
//
// The free space is cut recursively along straight lattice lines, guillotine fashion. A line is cheap where
// few moves cross it (along a wall, through a doorway) and where it leaves two parts of balanced size and
// compact shape. A block is cut while its free cells are not connected, while it is larger than the share of
// one macro-state (|covered| / target, with a tolerance), or while a wall with a doorway crosses most of it
// (two rooms in one block). The leaves are rectangles of cells (C1 on square lattices: convex) whose free
// cells are connected; blocks that violate C3 (too many neighbours, or neighbours that cannot each have an
// action of their own) are cut further until the checker passes, and slivers are merged into a neighbour
// with which they form a rectangle. Deterministic for a map.
#pragma once

#include <vector>

#include "cfq/discretisation/free_space.hpp"
#include "cfq/discretisation/lattice.hpp"

namespace cfq::discretisation {

// The table m(s): every free cell in one macro-state, the wall cells of a macro-state's rectangle in it, the
// other wall cells -1. With goal cells, the blocks that hold them are cut along the goal's bounding box.
// Throws PartitionError when target < 1 or above the free cells.
[[nodiscard]] std::vector<int> rooms_partition(const Lattice& lattice, const FreeSpace& free_space,
                                               int target, const std::vector<int>& goal_cells = {});

}  // namespace cfq::discretisation
