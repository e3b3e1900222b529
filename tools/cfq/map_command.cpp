// cfq map FILE --out DIR: pictures of each variant's scenario as cfq sees it (walls and unknown space,
// patches, goal, reachable starts, cut-off pockets, macro-states), drawn by tools/cfq/plot.py from
// DIR/VARIANT/cells.csv.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <utility>

#include "cfq/scenario/image.hpp"

#include "cfq/discretisation/segmentation_score.hpp"
#include "cfq/experiment/load.hpp"
#include "cfq/experiment/runner.hpp"
#include "cfq/experiment/scenario_map.hpp"
#include "cfq/learning/learners.hpp"
#include "cfq/learning/make_agent.hpp"
#include "cfq/scenario/loader.hpp"
#include "cfq/scenario/variant_file_name.hpp"
#include "commands.hpp"
#include "plots.hpp"

namespace cfq::cli {

namespace {

struct MapOptions {
  ScenarioOptions scenario;
  std::vector<std::string> variants;  // --variant: only these (all when empty)
  std::string out = "map";
  std::string truth;  // a ground-truth room image of the map (the benchmark's NAME-rooms.png)
  bool quiet = false;
};

// The benchmark's true rooms: the white (>= 250 of 255) regions of an image of the map's size, specks under
// a square metre left out; placed as the map's image is.
discretisation::RoomRaster read_truth(const std::filesystem::path& file, const scenario::WorldConfig& world) {
  if (!world.raster || world.map_file.empty())
    throw std::invalid_argument("--truth needs a scenario whose world.map is a map image");
  const scenario::MapImage image = scenario::read_map_image(file);
  const scenario::Raster& map = *world.raster;
  if (image.width != map.width || image.height != map.height) {
    throw std::invalid_argument("--truth " + file.string() + ": the image is " + std::to_string(image.width) +
                                " x " + std::to_string(image.height) + " pixels, the map " +
                                std::to_string(map.width) + " x " + std::to_string(map.height));
  }
  // Rows of the image run top to bottom, the raster's bottom to top.
  std::vector<std::uint8_t> white(static_cast<std::size_t>(image.width) * image.height, 0);
  for (int row = 0; row < image.height; ++row) {
    for (int x = 0; x < image.width; ++x) {
      const float shade = image.shade[static_cast<std::size_t>(image.height - 1 - row) * image.width + x];
      white[static_cast<std::size_t>(row) * image.width + x] = shade >= 250.0f / 255.0f ? 1 : 0;
    }
  }
  const int min_pixels = static_cast<int>(std::ceil(1.0 / (map.resolution * map.resolution)));
  return discretisation::rooms_of(white, image.width, image.height, map.origin, map.resolution, min_pixels);
}

void print_score(const discretisation::SegmentationScore& score, int macro_states) {
  std::cout << "true rooms: " << score.rooms.size() << ", macro-states: " << macro_states << "\n";
  std::cout << "room   area (m2)   best macro-state   recall\n";
  for (const discretisation::RoomMatch& r : score.rooms) {
    char line[96];
    std::snprintf(line, sizeof line, "%4d %11.1f %18d %8.2f\n", r.room, r.area, r.best_macro_state, r.recall);
    std::cout << line;
  }
  char line[128];
  std::snprintf(line, sizeof line, "mean recall %.3f, mean precision %.3f (over %d macro-states in rooms)\n",
                score.mean_recall, score.mean_precision, score.macro_states_scored);
  std::cout << line;
}

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A variant's picture: its folder, and the cells.csv it draws.
struct Picture {
  const experiment::Space* space;
  std::filesystem::path dir;
  std::string cells;
};

int run(const MapOptions& options) {
  const std::vector<experiment::Space> spaces =
      experiment::load_spaces(options.scenario.file, options.scenario.overrides, options.variants);
  std::vector<Picture> pictures;
  for (const experiment::Space& space : spaces) {
    const std::filesystem::path dir =
        std::filesystem::path(options.out) / scenario::variant_file_name(space.layout->scenario().variant);
    std::filesystem::create_directories(dir);
    experiment::write_scenario_cells(*space.layout, *space.macro_states, dir / "cells.csv");
    pictures.push_back({&space, dir, file_text(dir / "cells.csv")});
  }
  // Variants that see the same scenario and macro-states (a file's learners on one floor) share one picture,
  // in the folder of the first whose learner has macro-states (else the first).
  const auto has_macro_states = [](const Picture& p) {
    return learning::learner(p.space->layout->scenario().learning.algorithm).traits.tables_on_macro_states;
  };
  std::vector<const Picture*> shown;
  for (const Picture& p : pictures) {
    const auto same =
        std::find_if(shown.begin(), shown.end(), [&](const Picture* s) { return s->cells == p.cells; });
    if (same == shown.end()) {
      shown.push_back(&p);
    } else if (!has_macro_states(**same) && has_macro_states(p)) {
      *same = &p;
    }
  }
  std::vector<std::string> plot_arguments{"--map"};
  for (const Picture& p : pictures) {
    const auto& layout = p.space->layout;
    const auto& macro_states = p.space->macro_states;
    const auto mine =
        std::find_if(shown.begin(), shown.end(), [&](const Picture* s) { return s->cells == p.cells; });
    if (*mine != &p) {
      std::filesystem::remove_all(p.dir);
      if (!options.quiet)
        std::cout << "variant " << layout->scenario().variant << ": as variant "
                  << (*mine)->space->layout->scenario().variant << "\n";
      continue;
    }
    if (!options.quiet) {
      std::cout << "wrote " << (p.dir / "cells.csv").string() << ": " << layout->free_space().free_count()
                << " free cells (" << layout->start_cells().size() << " can start an episode, "
                << layout->cut_off_cells().size() << " cut off from the goal), " << macro_states->count()
                << " macro-states\n";
    }
    plot_arguments.push_back(p.dir.string());
    if (!options.truth.empty()) {
      print_score(discretisation::score_segmentation(layout->lattice(), *macro_states,
                                                     read_truth(options.truth, layout->scenario().world)),
                  macro_states->count());
    }
  }
  return draw_plots(plot_arguments, options.quiet);
}

}  // namespace

Subcommand add_map(CLI::App& app) {
  auto options = std::make_shared<MapOptions>();
  CLI::App* command =
      app.add_subcommand("map", "Draw each variant's scenario and macro-states as cfq sees them");
  add_scenario_options(*command, options->scenario);
  command->add_option("--variant", options->variants, "only the variant of this name (repeatable)");
  command->add_option("--out", options->out, "output directory");
  command->add_option(
      "--truth", options->truth,
      "a ground-truth room image of the map (white rooms): print the macro-states' per-room recall "
      "and precision by area, as the room-segmentation benchmark scores them");
  command->add_flag("--quiet", options->quiet, "print only the figures' paths");
  return {command, [options](const Context&) { return run(*options); }};
}

}  // namespace cfq::cli
