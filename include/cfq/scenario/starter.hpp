// A starter scenario for a user's own map (`cfq init MAP.yaml`, issue 34): plain data in (the map, the goal
// in metres or in pixels of the map's image, the robot), the commented YAML text out. The cells follow the
// map's resolution and the robot's size; the macro-states are derived from the map; the goal is checked by
// the caller loading the text as any scenario (free, reachable: the loader's own checks).
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cfq/scenario/config.hpp"

namespace cfq::scenario {

struct StarterRequest {
  std::filesystem::path map;  // the map's YAML descriptor (ROS map_server's)
  std::optional<Vec2> goal;   // m, in the map's frame
  std::optional<std::array<int, 2>>
      goal_pixel;  // (column from the left, row from the top) of the map's image
  RobotPreset preset = RobotPreset::none;
  std::filesystem::path out;  // where the scenario will be written (the map is named from it)
};

// How CFQ steers a preset's robot fastest, as the shipped files in scenarios/turtlebot3/ have it: the
// orientation sectors for every variant (0: the default) and CFQ's turn rates (empty: the preset's three),
// measured in docs/algorithms.md (D6 for the burger, D7 for the waffle pi). The planners keep the preset's
// commands, with which they are fastest.
struct PresetSteering {
  int headings = 0;
  std::vector<double> cfq_turn_rates;
  std::string_view reading;  // where the choice is measured
};
[[nodiscard]] PresetSteering preset_steering(RobotPreset preset);

struct Starter {
  std::string yaml;  // the scenario, commented
  int cols = 0;      // the lattice
  int rows = 0;
  double cell = 0.0;         // m, the cells' side
  Vec2 goal = Vec2::Zero();  // m, the goal square's centre
};

// The cells' side for a robot of `radius` on a map of `resolution` m per pixel: the radius rounded to whole
// pixels (at least one), grown until the lattice of an extent `width` x `height` m fits max_lattice_cells.
[[nodiscard]] double starter_cell_size(double radius, double resolution, double width, double height);

// Throws ScenarioError (the map's own errors, located) or std::invalid_argument (no goal, a goal pixel or
// point off the map).
[[nodiscard]] Starter plan_starter(const StarterRequest& request);

}  // namespace cfq::scenario
