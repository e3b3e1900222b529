// The scenario as cfq sees it, cell by cell, for pictures (`cfq map`, and the macro-state figures of `cfq
// run`): what each lattice cell is, and a colour for each macro-state that no neighbouring macro-state
// shares.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "cfq/discretisation/macro_states.hpp"
#include "cfq/world/layout.hpp"

namespace cfq::experiment {

// What a lattice cell is in a picture of the scenario.
enum class CellKind { free, wall, unknown, cut_off };
[[nodiscard]] std::string_view cell_kind_name(CellKind kind);
[[nodiscard]] CellKind cell_kind(const world::Layout& layout, int cell);

// A colour index per macro-state such that two macro-states with lattice-neighbouring cells never share one
// (greedy colouring in index order: at most the largest number of neighbours + 1 colours). tools/cfq/plot.py
// maps the index onto its palette.
[[nodiscard]] std::vector<int> macro_colours(const discretisation::Lattice& lattice,
                                             const discretisation::MacroStates& macro_states);

// cells.csv of `cfq map`: col,row,x,y,kind,goal,start,patch,macro_state,colour, one row per cell.
// The ground patches' names in index order, as CSV fields (the maps' patch_name column).
[[nodiscard]] std::vector<std::string> patch_names(const world::Layout& layout);

void write_scenario_cells(const world::Layout& layout, const discretisation::MacroStates& macro_states,
                          const std::filesystem::path& file);

}  // namespace cfq::experiment
