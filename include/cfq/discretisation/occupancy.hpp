// Which lattice cells are walls (world.occupancy). `any`: a cell is a wall when any obstacle overlaps it with
// positive area, be it a wall shape, an obstacle pixel of the map or keepout raster, or the outside of a
// raster whose outside is an obstacle: the conservative rule of costmaps, so that a wall one pixel thin stays
// closed on a coarser lattice. `centre`: when the cell's centre lies on an obstacle.
#pragma once

#include <cstdint>
#include <vector>

#include "cfq/discretisation/lattice.hpp"
#include "cfq/scenario/config.hpp"

namespace cfq::discretisation {

// 1 for a free cell, 0 for a wall, in cell order.
[[nodiscard]] std::vector<std::uint8_t> free_cells(const Lattice& lattice,
                                                   const scenario::WorldConfig& world);

}  // namespace cfq::discretisation
