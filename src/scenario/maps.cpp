#include "cfq/scenario/maps.hpp"

#include <algorithm>

#include "cfq/scenario/reader.hpp"

namespace cfq::scenario {

namespace {

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  for (const char c : text) {
    if (c == '\n') {
      lines.push_back(line);
      line.clear();
    } else if (c != '\r') {
      line += c;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

AsciiMap parse_ascii_map(const Node& node, const std::string& key_path,
                         const std::vector<std::string>& patch_names) {
  MapReader reader(node, key_path);
  const double cell = as_number(reader.required("cell"), reader.child_path("cell"), map_cell_size);
  const Node& rows_node = reader.required("rows");
  const std::string rows_path = reader.child_path("rows");
  const std::string text = as_string(rows_node, rows_path);
  Vec2 origin = Vec2::Zero();
  if (const Node* o = reader.optional("origin")) origin = as_point(*o, reader.child_path("origin"));

  std::map<char, std::string> legend{{'#', "wall"}, {'.', "free"}, {'G', "goal"}, {'S', "start"}};
  if (const Node* legend_node = reader.optional("legend")) {
    const std::string legend_path = reader.child_path("legend");
    MapReader legend_reader(*legend_node, legend_path);
    for (const Node::Entry& entry : legend_node->entries) {
      const std::string path = legend_path + "." + entry.key;
      if (entry.key.size() != 1)
        throw ScenarioError(entry.key_where, path, "a legend key must be one character");
      const std::string meaning = as_string(entry.value, path);
      const bool builtin = meaning == "wall" || meaning == "free" || meaning == "goal" || meaning == "start";
      if (!builtin && std::find(patch_names.begin(), patch_names.end(), meaning) == patch_names.end()) {
        fail(entry.value, path,
             "'" + meaning + "' is neither wall, free, goal, start nor a ground patch's name");
      }
      legend[entry.key[0]] = meaning;
    }
  }
  reader.finish();

  const std::vector<std::string> lines = split_lines(text);
  if (lines.empty()) fail(rows_node, rows_path, "the map has no rows");
  // A block scalar's first row is on the line after its indicator.
  const int first_line = rows_node.where.line + (text.find('\n') != std::string::npos ? 1 : 0);
  AsciiMap map;
  map.raster.origin = origin;
  map.raster.resolution = cell;
  map.raster.width = static_cast<int>(lines.front().size());
  map.raster.height = static_cast<int>(lines.size());
  map.raster.occupied.assign(static_cast<std::size_t>(map.raster.width) * map.raster.height, 0);
  for (int i = 0; i < map.raster.height; ++i) {
    const Location row_where{rows_node.where.file, first_line + i, rows_node.where.column};
    const std::string row_path = rows_path + "[" + std::to_string(i) + "]";
    if (static_cast<int>(lines[i].size()) != map.raster.width) {
      throw ScenarioError(row_where, row_path,
                          "row has " + std::to_string(lines[i].size()) + " characters, the first row has " +
                              std::to_string(map.raster.width));
    }
    const int row = map.raster.height - 1 - i;  // the first text row is the top of the world
    for (int col = 0; col < map.raster.width; ++col) {
      const auto it = legend.find(lines[i][col]);
      if (it == legend.end()) {
        throw ScenarioError(row_where, row_path,
                            std::string("character '") + lines[i][col] + "' is not in the legend");
      }
      const Rect rect{origin.x() + col * cell, origin.y() + row * cell, origin.x() + (col + 1) * cell,
                      origin.y() + (row + 1) * cell};
      const std::string& meaning = it->second;
      if (meaning == "wall") {
        map.raster.occupied[static_cast<std::size_t>(row) * map.raster.width + col] = 1;
      } else if (meaning == "goal") {
        map.goal_cells.push_back(rect);
      } else if (meaning == "start") {
        map.start_points.emplace_back(0.5 * (rect.xmin + rect.xmax), 0.5 * (rect.ymin + rect.ymax));
      } else if (meaning != "free") {
        map.patch_cells[meaning].push_back(rect);
      }
    }
  }
  return map;
}

}  // namespace cfq::scenario
