#include "cfq/experiment/scenario_map.hpp"

#include <catch2/catch.hpp>

#include <fstream>

#include "cfq/experiment/spaces.hpp"
#include "cfq/learning/make_agent.hpp"
#include "support/layouts.hpp"
#include "support/temp_dir.hpp"

using namespace cfq;

TEST_CASE("scenario map: no two neighbouring macro-states share a colour", "[experiment][map]") {
  const auto layout = test::house_layout({"macro_states.uniform=[6, 6]"});
  const auto macro_states = experiment::build_macro_states(*layout);
  const std::vector<int> colours = experiment::macro_colours(layout->lattice(), *macro_states);
  const auto& lattice = layout->lattice();
  int borders = 0;
  for (int cell = 0; cell < lattice.num_cells(); ++cell) {
    const int m = macro_states->of(cell);
    if (m < 0) continue;
    for (int a = 0; a < lattice.num_actions(); ++a) {
      const int next = lattice.neighbour(cell, a);
      if (next < 0 || macro_states->of(next) < 0 || macro_states->of(next) == m) continue;
      ++borders;
      CHECK(colours[m] != colours[macro_states->of(next)]);
    }
  }
  CHECK(borders > 0);
}

TEST_CASE("scenario map: cells.csv names each cell's kind and patch", "[experiment][map]") {
  const auto layout = test::house_layout(
      {"world.ground.patches=[{name: wet, rect: [6, 6, 8, 8], friction: 0.2}]", "physics.backend=grid"});
  const auto macro_states = experiment::build_macro_states(*layout);
  test::TempDir dir;
  experiment::write_scenario_cells(*layout, *macro_states, dir.path() / "cells.csv");
  std::ifstream in(dir.path() / "cells.csv");
  std::string header, line;
  std::getline(in, header);
  CHECK(header == "col,row,x,y,kind,goal,start,patch,macro_state,colour,patch_name");
  int wet = 0, walls = 0, rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    wet += line.ends_with(",wet");
    walls += line.find(",wall,") != std::string::npos;
  }
  CHECK(rows == layout->lattice().num_cells());
  CHECK(wet == 20 * 20);  // every cell whose centre lies in the 2 m x 2 m patch (0.1 m cells), walls too
  CHECK(walls == layout->lattice().num_cells() - layout->free_space().free_count() -
                     static_cast<int>(layout->cut_off_cells().size()));
}
