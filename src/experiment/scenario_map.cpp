#include "cfq/experiment/scenario_map.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include "cfq/core/atomic_file.hpp"
#include "cfq/experiment/outputs.hpp"

namespace cfq::experiment {

std::string_view cell_kind_name(CellKind kind) {
  constexpr std::string_view names[] = {"free", "wall", "unknown", "cut_off"};
  return names[static_cast<int>(kind)];
}

CellKind cell_kind(const world::Layout& layout, int cell) {
  if (layout.free_space().is_free(cell)) return CellKind::free;
  if (layout.is_cut_off(cell)) return CellKind::cut_off;
  const auto& world = layout.scenario().world;
  const auto centre = layout.lattice().centre(cell);
  if (world.raster && world.raster->value_at(centre) == scenario::raster_unknown) return CellKind::unknown;
  return CellKind::wall;
}

std::vector<int> macro_colours(const discretisation::Lattice& lattice,
                               const discretisation::MacroStates& macro_states) {
  std::vector<std::set<int>> neighbours(macro_states.count());
  for (int cell = 0; cell < lattice.num_cells(); ++cell) {
    const int m = macro_states.of(cell);
    if (m < 0) continue;
    for (const int n : lattice.neighbours(cell)) {
      const int other = macro_states.of(n);
      if (other >= 0 && other != m) neighbours[m].insert(other);
    }
  }
  std::vector<int> colour(macro_states.count(), -1);
  for (int m = 0; m < macro_states.count(); ++m) {
    std::vector<char> used(neighbours[m].size() + 1, 0);
    for (const int n : neighbours[m]) {
      if (colour[n] >= 0 && colour[n] < static_cast<int>(used.size())) used[colour[n]] = 1;
    }
    colour[m] = static_cast<int>(std::find(used.begin(), used.end(), 0) - used.begin());
  }
  return colour;
}

std::vector<std::string> patch_names(const world::Layout& layout) {
  std::vector<std::string> names;
  for (const scenario::Patch& p : layout.scenario().world.ground.patches) names.push_back(csv_field(p.name));
  return names;
}

void write_scenario_cells(const world::Layout& layout, const discretisation::MacroStates& macro_states,
                          const std::filesystem::path& file) {
  const auto& lattice = layout.lattice();
  const std::vector<int> colours = macro_colours(lattice, macro_states);
  std::vector<char> start(lattice.num_cells(), 0);
  for (const int cell : layout.start_cells()) start[cell] = 1;
  std::ostringstream csv;
  csv.precision(9);
  const std::vector<std::string> names = patch_names(layout);
  csv << "col,row,x,y,kind,goal,start,patch,macro_state,colour,patch_name\n";
  for (int cell = 0; cell < lattice.num_cells(); ++cell) {
    const int m = macro_states.of(cell);
    const int patch = layout.patch_of_cell(cell);
    const auto centre = lattice.centre(cell);
    csv << lattice.col_of(cell) << ',' << lattice.row_of(cell) << ',' << centre.x() << ',' << centre.y()
        << ',' << cell_kind_name(cell_kind(layout, cell)) << ',' << (layout.is_goal_cell(cell) ? 1 : 0) << ','
        << int{start[cell]} << ',' << patch << ',' << m << ',' << (m >= 0 ? colours[m] : -1) << ','
        << (patch >= 0 ? names[static_cast<std::size_t>(patch)] : std::string()) << '\n';
  }
  core::write_file_atomically(file, csv.str());
}

}  // namespace cfq::experiment
