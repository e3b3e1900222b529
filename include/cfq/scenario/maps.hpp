// Occupancy maps of the scenario format: a ROS map_server map (YAML + PGM) or an ASCII map.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "cfq/scenario/config.hpp"
#include "cfq/scenario/document.hpp"

namespace cfq::scenario {

// Loads the ROS map named by `node` (a path relative to the file holding it) with map_server's semantics:
// `image` relative to the map YAML, `resolution` m/pixel, `origin` [x, y, yaw] of the lower-left pixel,
// occupancy p = negate ? shade : 1 - shade with shade = value / max, occupied when p > occupied_thresh. Image
// rows run top to bottom while y runs up.
[[nodiscard]] Raster load_ros_map(const Node& node, const std::string& key_path);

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
