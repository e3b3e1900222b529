#include "cfq/scenario/occupancy_grid.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "cfq/core/read_file.hpp"
#include "cfq/scenario/reader.hpp"

namespace cfq::scenario {

namespace {

std::filesystem::path relative_to(const Node& node, const std::string& name) {
  const std::filesystem::path path(name);
  if (path.is_absolute()) return path;
  return std::filesystem::path(node.where.file).parent_path() / path;
}

// The kind of image a file's first bytes say it is (PGM, PNG, BMP), or empty: world.map given the image
// instead of its YAML descriptor read as YAML and failed on its bytes (issue 34).
std::string image_kind(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char head[8] = {};
  in.read(head, sizeof head);
  const std::string_view bytes(head, static_cast<std::size_t>(in.gcount()));
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '2' || bytes[1] == '5')) return "a PGM image";
  if (bytes.substr(0, 4) == "\x89PNG") return "a PNG image";
  if (bytes.substr(0, 2) == "BM") return "a BMP image";
  return {};
}

}  // namespace

int occupancy_value(const MapImage& image, std::size_t pixel, const MapThresholds& t) {
  double shade = image.shade[pixel];
  const bool opaque = image.alpha[pixel] == 255;
  if (t.mode == MapMode::raw) {
    const double percent = std::round(shade * 255.0);
    return percent >= occupancy_free && percent <= occupancy_occupied ? static_cast<int>(percent)
                                                                      : occupancy_unknown;
  }
  if (t.mode == MapMode::trinary && image.has_alpha) {
    // Nav2 averages the alpha in with the colour channels in trinary mode, to keep map_server's behaviour.
    shade = (shade * image.colours + image.alpha[pixel] / 255.0) / (image.colours + 1);
  }
  const double p = t.negate ? shade : 1.0 - shade;
  if (t.mode == MapMode::scale && !opaque) return occupancy_unknown;
  // Strict comparisons, as Nav2's map_io code has them (its header comment and ROS 1's docs say >= and <=;
  // they differ only for a pixel exactly on a threshold).
  if (t.occupied_thresh < p) return occupancy_occupied;
  if (p < t.free_thresh) return occupancy_free;
  if (t.mode == MapMode::trinary) return occupancy_unknown;
  return static_cast<int>(std::rint((p - t.free_thresh) / (t.occupied_thresh - t.free_thresh) * 100.0));
}

OccupancyGrid load_ros_map(const Node& node, const std::string& key_path) {
  const std::string name = as_string(node, key_path);
  const std::filesystem::path file = relative_to(node, name);
  if (const std::string problem = core::regular_file_problem(file); !problem.empty())
    fail(node, key_path, "cannot read map file '" + file.string() + "': " + problem);
  if (const std::string kind = image_kind(file); !kind.empty()) {
    std::string message = "'";
    message += name;
    message += "' is ";
    message += kind;
    message += ": give the map's YAML descriptor (ROS map_server's: image, resolution, origin), as '";
    message += std::filesystem::path(name).replace_extension(".yaml").string();
    message += "' beside it would be";
    fail(node, key_path, message);
  }
  const Node map_document = load_document(file);
  MapReader reader(map_document, "");
  const Node& image_node = reader.required("image");
  const double resolution = as_number(reader.required("resolution"), "resolution", map_cell_size);
  const Node& origin_node = reader.required("origin");
  const std::vector<double> origin = as_numbers(origin_node, "origin", 3, coordinate);
  if (origin[2] != 0.0) fail(origin_node.items[2], "origin[2]", "rotated maps (yaw != 0) are not supported");
  MapThresholds thresholds;
  thresholds.negate = reader.integer("negate", 0, Range{0, 1}) != 0;
  thresholds.occupied_thresh = reader.number("occupied_thresh", 0.65, unit_interval);
  thresholds.free_thresh = reader.number("free_thresh", 0.196, unit_interval);
  // A threshold error points at the threshold the map gives (either may be left at its default).
  const Node* free_node = map_document.find("free_thresh");
  const Node* occupied_node = map_document.find("occupied_thresh");
  const Node& threshold_where = free_node != nullptr       ? *free_node
                                : occupied_node != nullptr ? *occupied_node
                                                           : map_document;
  const std::string threshold_key =
      free_node != nullptr || occupied_node == nullptr ? "free_thresh" : "occupied_thresh";
  if (thresholds.free_thresh > thresholds.occupied_thresh) {
    fail(threshold_where, threshold_key, "free_thresh must not exceed occupied_thresh");
  }
  thresholds.mode = static_cast<MapMode>(reader.choice("mode", 0, {"trinary", "scale", "raw"}));
  if (thresholds.mode == MapMode::scale && thresholds.free_thresh == thresholds.occupied_thresh) {
    fail(threshold_where, threshold_key, "mode scale needs free_thresh < occupied_thresh");
  }
  reader.finish();

  const std::filesystem::path image_file = relative_to(image_node, as_string(image_node, "image"));
  MapImage image;
  try {
    image = read_map_image(image_file);
  } catch (const std::runtime_error& e) {
    fail(image_node, "image", e.what());
  }
  OccupancyGrid grid;
  grid.origin = Vec2(origin[0], origin[1]);
  grid.resolution = resolution;
  grid.width = image.width;
  grid.height = image.height;
  grid.file = std::filesystem::absolute(file).lexically_normal().string();
  grid.values.resize(static_cast<std::size_t>(image.width) * image.height);
  for (int image_row = 0; image_row < image.height; ++image_row) {
    const int row = image.height - 1 - image_row;  // image rows run top to bottom, y runs up
    for (int col = 0; col < image.width; ++col) {
      const std::size_t pixel = static_cast<std::size_t>(image_row) * image.width + col;
      grid.values[static_cast<std::size_t>(row) * image.width + col] =
          static_cast<std::int8_t>(occupancy_value(image, pixel, thresholds));
    }
  }
  return grid;
}

}  // namespace cfq::scenario
