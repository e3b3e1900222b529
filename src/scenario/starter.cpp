#include "cfq/scenario/starter.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "cfq/scenario/document.hpp"
#include "cfq/scenario/error.hpp"
#include "cfq/scenario/occupancy_grid.hpp"

namespace cfq::scenario {

namespace {

// A number as the starter writes it: metres to the millimetre, no trailing zeros beyond one decimal.
std::string metres(double value) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << value;
  std::string text = out.str();
  while (text.size() > 1 && text.back() == '0' && text[text.size() - 2] != '.') text.pop_back();
  return text;
}

// The goal's centre in metres: given, or the middle of the image pixel (column from the left, row from the
// top, as an image viewer shows it).
Vec2 goal_point(const StarterRequest& request, const OccupancyGrid& grid) {
  if (request.goal) return *request.goal;
  if (!request.goal_pixel) throw std::invalid_argument("give the goal: --goal X,Y (m) or --goal-pixel U,V");
  const auto [u, v] = *request.goal_pixel;
  if (u < 0 || v < 0 || u >= grid.width || v >= grid.height) {
    throw std::invalid_argument("--goal-pixel " + std::to_string(u) + "," + std::to_string(v) +
                                " lies outside the map's image of " + std::to_string(grid.width) + " x " +
                                std::to_string(grid.height) + " pixels");
  }
  return {grid.origin.x() + (u + 0.5) * grid.resolution,
          grid.origin.y() + (grid.height - v - 0.5) * grid.resolution};
}

// The map's value under a point (-1 unknown, 0 free, 100 occupied; outside the image: unknown).
int value_at(const OccupancyGrid& grid, const Vec2& p) {
  const int col = static_cast<int>(std::floor((p.x() - grid.origin.x()) / grid.resolution));
  const int row = static_cast<int>(std::floor((p.y() - grid.origin.y()) / grid.resolution));
  if (col < 0 || row < 0 || col >= grid.width || row >= grid.height) return -1;
  return grid.value(col, row);
}

// A YAML single-quoted scalar: a path or a name with spaces, colons or a '#' stays one string.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    out += c;
    if (c == '\'') out += '\'';
  }
  out += "'";
  return out;
}

std::string point_text(const Vec2& p) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on a literal + std::string chain.
  std::string text = "(";
  text += metres(p.x());
  text += ", ";
  text += metres(p.y());
  text += ")";
  return text;
}

// A CFQ variant's robot commands for the preset's steering, as a flow-style YAML fragment ("" for none).
std::string cfq_commands(const PresetSteering& steering) {
  if (steering.cfq_turn_rates.empty()) return {};
  std::string text = ", robot: {commands: {turn_rates: [";
  for (std::size_t i = 0; i < steering.cfq_turn_rates.size(); ++i) {
    if (i > 0) text += ", ";
    text += metres(steering.cfq_turn_rates[i]);
  }
  text += "]}}";
  return text;
}

}  // namespace

PresetSteering preset_steering(RobotPreset preset) {
  switch (preset) {
    case RobotPreset::turtlebot3_burger:
      return {0, {-1.0, -0.5, 0.0, 0.5, 1.0}, "D6"};
    case RobotPreset::turtlebot3_waffle_pi:
      return {16, {-1.0, -0.5, -0.25, 0.0, 0.25, 0.5, 1.0}, "D7"};
    case RobotPreset::none:
      break;
  }
  return {};
}

double starter_cell_size(double radius, double resolution, double width, double height) {
  // Whole pixels k, so that a cell's border lies on the image's; 1e-9 keeps 1000 / 0.5 at 2,000 cells.
  const auto cells = [&](double cell) {
    return std::ceil(width / cell - 1e-9) * std::ceil(height / cell - 1e-9);
  };
  double pixels = std::max(1.0, std::round(radius / resolution));
  while (cells(pixels * resolution) > static_cast<double>(max_lattice_cells)) pixels += 1.0;
  return pixels * resolution;
}

Starter plan_starter(const StarterRequest& request) {
  const std::filesystem::path map = std::filesystem::absolute(request.map);
  // The map read as world.map reads it, from a one-key document naming it (its errors located in its own
  // file).
  std::string document_text = "map: ";
  document_text += quoted(map.string());
  document_text += "\n";
  const Node document = parse_yaml(document_text, "cfq init");
  OccupancyGrid grid;
  try {
    grid = load_ros_map(*document.find("map"), "map");
  } catch (const ScenarioError& e) {
    // A problem of the command line's MAP itself (not of a file it names) is said as the command's own.
    if (e.where().file != "cfq init") throw;
    throw std::invalid_argument(request.map.string() + ": " + e.message());
  }
  const double width = grid.width * grid.resolution;
  const double height = grid.height * grid.resolution;
  const Vec2 goal = goal_point(request, grid);
  if (value_at(grid, goal) != 0) {
    const int value = value_at(grid, goal);
    throw std::invalid_argument("the goal " + point_text(goal) + " lies on " +
                                (value < 0 ? std::string("unknown space") : "an occupied pixel") +
                                " of the map (value " + std::to_string(value) + "): give a free point");
  }
  const PresetFigures robot = preset_figures(request.preset);
  Starter starter;
  starter.cell = starter_cell_size(robot.radius, grid.resolution, width, height);
  starter.cols = static_cast<int>(std::ceil(width / starter.cell - 1e-9));
  starter.rows = static_cast<int>(std::ceil(height / starter.cell - 1e-9));
  starter.goal = goal;
  // A goal square of two cells or half a metre, whichever is larger, clipped to the map.
  const double half = std::max(starter.cell, 0.25);
  const double x0 = std::max(grid.origin.x(), goal.x() - half);
  const double y0 = std::max(grid.origin.y(), goal.y() - half);
  const double x1 = std::min(grid.origin.x() + starter.cols * starter.cell, goal.x() + half);
  const double y1 = std::min(grid.origin.y() + starter.rows * starter.cell, goal.y() + half);

  const std::filesystem::path out_dir = std::filesystem::absolute(request.out).parent_path();
  const std::string map_name = std::filesystem::relative(map, out_dir).generic_string();
  const std::string name = request.map.stem().string();
  const std::string preset(robot_preset_names[static_cast<std::size_t>(request.preset)]);
  std::ostringstream y;
  y << "# A starter scenario for " << request.map.filename().string()
    << ", written by `cfq init` (docs/maps.md).\n"
    << "# Check it, then learn:  cfq check " << request.out.filename().string() << "  &&  cfq run "
    << request.out.filename().string() << "\n"
    << "name: " << quoted(name) << "\n"
    << "seed: 1\n"
    << "world:\n"
    << "  map: " << quoted(map_name) << "\n"
    << "  unknown: wall   # space the map leaves unknown is a wall: no start or route through it\n"
    << "# The goal: a square of " << metres(2 * half) << " m around " << point_text(goal)
    << (request.goal_pixel ? " (the image's pixel " + std::to_string((*request.goal_pixel)[0]) + ", " +
                                 std::to_string((*request.goal_pixel)[1]) + ")"
                           : std::string())
    << ", in metres of the map's frame.\n"
    << "goal: {rect: [" << metres(x0) << ", " << metres(y0) << ", " << metres(x1) << ", " << metres(y1)
    << "]}\n"
    << "start: {random: free}   # any free cell from which the goal can be reached\n";
  if (request.preset != RobotPreset::none) {
    y << "robot: {preset: " << preset << "}   # a differential drive: docs/physics.md\n";
  } else {
    y << "robot: {radius: " << metres(robot.radius) << ", speed: " << metres(robot.speed)
      << "}   # a disc; robot.preset: turtlebot3_burger for a TurtleBot3 (docs/physics.md)\n";
  }
  const PresetSteering steering = preset_steering(request.preset);
  y << "# Cells of " << metres(starter.cell) << " m: about the robot's radius, in whole pixels of the map's "
    << metres(grid.resolution) << " m.\n";
  if (steering.headings > 0) {
    y << "# " << steering.headings
      << " orientation sectors: the robot's slow turns want its heading known finely "
      << "(docs/algorithms.md, " << steering.reading << ").\n";
  }
  y << "discretisation: {lattice: square8, cells: [" << starter.cols << ", " << starter.rows << "]"
    << (steering.headings > 0 ? ", headings: " + std::to_string(steering.headings) : std::string()) << "}\n"
    << "macro_states: {auto: {}}   # derived from the map so that C1-C3 hold (docs/maps.md)\n"
    << "experiment: {runs: 4, episodes: 300, block: 20, final_window: 50, max_steps: 5000, evaluation: 100}\n"
    << "output: {dir: " << quoted("results/" + name) << "}\n"
    << "# CFQ against the planner that knows the ground, on the Box2D world and on the paper's grid world.\n";
  if (!steering.cfq_turn_rates.empty()) {
    y << "# CFQ with the turn rates it steers this robot fastest with, the planner with the preset's "
      << "(docs/algorithms.md, " << steering.reading << ").\n";
  }
  y << "variants:\n"
    << "  - {name: cfq, learning: {algorithm: cfq}" << cfq_commands(steering) << "}\n"
    << "  - {name: planner-ground, learning: {algorithm: planner-ground}}\n"
    << "  - {name: cfq-grid, physics: {backend: grid}, learning: {algorithm: cfq}" << cfq_commands(steering)
    << "}\n"
    << "  - {name: planner-ground-grid, physics: {backend: grid}, learning: {algorithm: planner-ground}}\n";
  starter.yaml = y.str();
  return starter;
}

}  // namespace cfq::scenario
