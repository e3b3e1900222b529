// A ROS map as Nav2's map_server serves it: an OccupancyGrid of values -1 (unknown), 0 (free) to 100
// (occupied), converted from the map image by the map YAML's mode and thresholds exactly as Nav2's map_io
// does (docs/maps.md). The world's walls, keepout masks and speed-mask patches are all read through it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cfq/scenario/config.hpp"
#include "cfq/scenario/document.hpp"
#include "cfq/scenario/image.hpp"

namespace cfq::scenario {

inline constexpr int occupancy_unknown = -1;
inline constexpr int occupancy_free = 0;
inline constexpr int occupancy_occupied = 100;

enum class MapMode { trinary, scale, raw };

struct MapThresholds {
  MapMode mode = MapMode::trinary;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
};

struct OccupancyGrid {
  Vec2 origin = Vec2::Zero();
  double resolution = 0.1;
  int width = 0;
  int height = 0;
  std::vector<std::int8_t> values;  // row-major from the BOTTOM row (as the OccupancyGrid message)
  std::string file;                 // the map YAML, absolute

  [[nodiscard]] int value(int col, int row) const {
    return values[static_cast<std::size_t>(row) * width + col];
  }
  // The raster whose cells are `select(value)` (0 = not set); `outside` is what lies beyond the image.
  template <typename Select>
  [[nodiscard]] Raster select(Select select, bool outside) const {
    Raster raster;
    raster.origin = origin;
    raster.resolution = resolution;
    raster.width = width;
    raster.height = height;
    raster.outside_set = outside;
    raster.occupied.resize(values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
      raster.occupied[i] = static_cast<std::uint8_t>(select(values[i]));
    return raster;
  }
};

// Nav2 map_io's conversion of one pixel: occupancy p = negate ? shade : 1 - shade (in trinary mode with an
// alpha channel the alpha is averaged in with the colours first); trinary: 100 when p > occupied_thresh, 0
// when p < free_thresh, else -1; scale: -1 for a pixel not fully opaque, 100 and 0 as trinary, else
// round((p - free_thresh) / (occupied_thresh - free_thresh) * 100); raw: round(shade * 255) when it lies in
// 0..100, else -1.
[[nodiscard]] int occupancy_value(const MapImage& image, std::size_t pixel, const MapThresholds& thresholds);

// Loads the map YAML that `node` names (a path relative to the file holding it): `image` relative to the map
// YAML, `resolution` m/pixel, `origin` [x, y, yaw] of the lower-left pixel, `negate`, `occupied_thresh`,
// `free_thresh` and `mode`. Errors are located in the map YAML, or at `node` when it cannot be read.
[[nodiscard]] OccupancyGrid load_ros_map(const Node& node, const std::string& key_path);

}  // namespace cfq::scenario
