// ASCII maps of the scenario format (ROS maps are read by occupancy_grid.hpp).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "cfq/scenario/config.hpp"
#include "cfq/scenario/document.hpp"

namespace cfq::scenario {

struct AsciiMap {
  Raster raster;
  std::vector<Rect> goal_cells;
  std::vector<Vec2> start_points;                        // centres of the start cells
  std::map<std::string, std::vector<Rect>> patch_cells;  // patch name -> its cells
};

// Reads the `ascii` map section; its first row is the TOP of the world. `patch_names` are the names a legend
// entry may use besides wall, free, goal and start.
[[nodiscard]] AsciiMap parse_ascii_map(const Node& node, const std::string& key_path,
                                       const std::vector<std::string>& patch_names);

}  // namespace cfq::scenario
