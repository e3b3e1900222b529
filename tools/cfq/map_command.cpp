// cfq map FILE --out DIR: pictures of each variant's scenario as cfq sees it (walls and unknown space,
// patches, goal, reachable starts, cut-off pockets, macro-states), drawn by tools/plot.py from
// DIR/VARIANT/cells.csv.
#include <iostream>
#include <memory>

#include "cfq/experiment/runner.hpp"
#include "cfq/experiment/scenario_map.hpp"
#include "cfq/learning/make_agent.hpp"
#include "cfq/scenario/loader.hpp"
#include "commands.hpp"
#include "plots.hpp"

namespace cfq::cli {

namespace {

struct MapOptions {
  ScenarioOptions scenario;
  std::string out = "map";
  bool quiet = false;
};

int run(const MapOptions& options) {
  std::vector<std::string> plot_arguments{"--map"};
  for (scenario::Scenario& s : scenario::load_scenarios(options.scenario.file, options.scenario.overrides)) {
    const auto layout = std::make_shared<const world::Layout>(std::move(s));
    const auto macro_states = learning::make_macro_states(*layout);
    const std::filesystem::path dir =
        std::filesystem::path(options.out) / experiment::file_name(layout->scenario().variant);
    std::filesystem::create_directories(dir);
    experiment::write_scenario_cells(*layout, *macro_states, dir / "cells.csv");
    if (!options.quiet) {
      std::cout << "wrote " << (dir / "cells.csv").string() << ": " << layout->free_space().free_count()
                << " free cells (" << layout->start_cells().size() << " can start an episode, "
                << layout->cut_off_cells().size() << " cut off from the goal), " << macro_states->count()
                << " macro-states\n";
    }
    plot_arguments.push_back(dir.string());
  }
  draw_plots(plot_arguments, options.quiet);
  return 0;
}

}  // namespace

Subcommand add_map(CLI::App& app) {
  auto options = std::make_shared<MapOptions>();
  CLI::App* command =
      app.add_subcommand("map", "Draw each variant's scenario and macro-states as cfq sees them");
  add_scenario_options(*command, options->scenario);
  command->add_option("--out", options->out, "output directory");
  command->add_flag("--quiet", options->quiet, "print only the figures' paths");
  return {command, [options](const Context&) { return run(*options); }};
}

}  // namespace cfq::cli
