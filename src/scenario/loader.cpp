#include "cfq/scenario/loader.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "cfq/core/read_file.hpp"
#include "cfq/scenario/maps.hpp"
#include "cfq/scenario/occupancy_grid.hpp"
#include "cfq/scenario/pgm.hpp"
#include "cfq/scenario/reader.hpp"

namespace cfq::scenario {

namespace {

Polygon as_polygon(const Node& node, const std::string& path) {
  if (!node.is_sequence() || node.items.size() < 3)
    fail(node, path, "expected a list of at least 3 [x, y] points");
  Polygon polygon;
  for (std::size_t i = 0; i < node.items.size(); ++i) {
    polygon.vertices.push_back(as_point(node.items[i], path + "[" + std::to_string(i) + "]"));
  }
  if (std::abs(polygon.signed_area()) <= 0.0) fail(node, path, "the polygon has no area");
  return polygon;
}

Circle as_circle(const Node& node, const std::string& path) {
  MapReader reader(node, path);
  Circle circle;
  circle.center = as_point(reader.required("center"), reader.child_path("center"));
  circle.radius = as_number(reader.required("radius"), reader.child_path("radius"),
                            Range{0.0, 2 * max_world_extent, true, false});
  reader.finish();
  return circle;
}

// A region: the union of any of rect, rects, polygon, polygons, circle and circles in `reader`'s map.
std::optional<Region> read_region(MapReader& reader) {
  Region region;
  if (const Node* rect = reader.optional("rect"))
    region.rects.push_back(as_rect(*rect, reader.child_path("rect")));
  if (const Node* polygon = reader.optional("polygon")) {
    region.polygons.push_back(as_polygon(*polygon, reader.child_path("polygon")));
  }
  if (const Node* circle = reader.optional("circle")) {
    region.circles.push_back(as_circle(*circle, reader.child_path("circle")));
  }
  const auto each = [&](std::string_view key, auto&& read) {
    const Node* list = reader.optional(key);
    if (list == nullptr) return;
    const std::string path = reader.child_path(key);
    if (!list->is_sequence()) fail(*list, path, "expected a list");
    for (std::size_t i = 0; i < list->items.size(); ++i)
      read(list->items[i], path + "[" + std::to_string(i) + "]");
  };
  each("rects", [&](const Node& n, const std::string& p) { region.rects.push_back(as_rect(n, p)); });
  each("polygons", [&](const Node& n, const std::string& p) { region.polygons.push_back(as_polygon(n, p)); });
  each("circles", [&](const Node& n, const std::string& p) { region.circles.push_back(as_circle(n, p)); });
  if (region.empty()) return std::nullopt;
  return region;
}

// Box2D welds polygon vertices closer than its linear slop (0.005 m) and asserts on a hull that degenerates:
// every wall must be at least twice that thick, along every edge.
constexpr double min_wall_size = 0.01;  // m; the messages below say 0.01

// The wall as Box2D will take it, or a located error naming what is too thin.
Polygon checked_wall(Polygon wall, const Node& node, const std::string& path) {
  const std::size_t n = wall.vertices.size();
  double longest = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double edge = (wall.vertices[(i + 1) % n] - wall.vertices[i]).norm();
    if (edge < min_wall_size) {
      fail(node, path, "edge " + std::to_string(i) + " is shorter than 0.01 m (Box2D merges such vertices)");
    }
    longest = std::max(longest, edge);
  }
  // A convex polygon's width across its longest edge is at least 2 area / perimeter; a sliver has almost
  // none.
  const double width = 2.0 * std::abs(wall.signed_area()) / longest;
  if (width < min_wall_size) {
    fail(node, path, "the wall is thinner than 0.01 m (Box2D cannot hold it)");
  }
  return wall;
}

Polygon read_wall(const Node& node, const std::string& path, std::optional<WallSegment>& segment_written) {
  MapReader reader(node, path);
  const Node* rect = reader.optional("rect");
  const Node* segment = reader.optional("segment");
  const Node* polygon = reader.optional("polygon");
  const Node* thickness_node = reader.optional("thickness");
  reader.finish();
  if ((rect != nullptr) + (segment != nullptr) + (polygon != nullptr) != 1) {
    fail(node, path, "a wall is exactly one of rect, segment or polygon");
  }
  if (thickness_node != nullptr && segment == nullptr) {
    fail(*thickness_node, path + ".thickness", "thickness applies only to a segment");
  }
  if (rect != nullptr) {
    const Rect r = as_rect(*rect, path + ".rect");
    return checked_wall(Polygon{{{r.xmin, r.ymin}, {r.xmax, r.ymin}, {r.xmax, r.ymax}, {r.xmin, r.ymax}}},
                        *rect, path + ".rect");
  }
  if (polygon != nullptr) {
    Polygon shape = as_polygon(*polygon, path + ".polygon");
    if (!shape.is_convex() || shape.vertices.size() > 8) {
      fail(*polygon, path + ".polygon",
           "a wall polygon must be convex with at most 8 vertices (split it into several)");
    }
    return checked_wall(std::move(shape), *polygon, path + ".polygon");
  }
  if (!segment->is_sequence() || segment->items.size() != 2) {
    fail(*segment, path + ".segment", "expected [[x0, y0], [x1, y1]]");
  }
  const Vec2 a = as_point(segment->items[0], path + ".segment[0]");
  const Vec2 b = as_point(segment->items[1], path + ".segment[1]");
  if ((b - a).norm() <= 0.0) fail(*segment, path + ".segment", "the segment has zero length");
  const double thickness = thickness_node == nullptr
                               ? default_wall_thickness
                               : as_number(*thickness_node, path + ".thickness", positive);
  segment_written = WallSegment{a, b, thickness};
  return checked_wall(thick_segment(a, b, thickness), *segment, path + ".segment");
}

// A ground patch from a Nav2 costmap filter mask: the pixels whose value (under the mask's own mode) lies in
// [low, high], e.g. a speed mask's zones.
PatchMask read_patch_mask(const Node& node, const std::string& path) {
  MapReader reader(node, path);
  const Node& map = reader.required("map");
  const Node& values = reader.required("values");
  reader.finish();
  const std::string values_path = path + ".values";
  if (!values.is_sequence() || values.items.size() != 2) fail(values, values_path, "expected [low, high]");
  const Range value_range{occupancy_unknown, occupancy_occupied};
  PatchMask mask;
  mask.low = static_cast<int>(as_integer(values.items[0], values_path + "[0]", value_range));
  mask.high = static_cast<int>(as_integer(values.items[1], values_path + "[1]", value_range));
  if (mask.low > mask.high) fail(values, values_path, "low must not exceed high");
  const OccupancyGrid grid = load_ros_map(map, path + ".map");
  mask.file = grid.file;
  mask.pixels =
      grid.select([&](int v) { return v >= mask.low && v <= mask.high ? raster_occupied : 0; }, false);
  if (std::find(mask.pixels.occupied.begin(), mask.pixels.occupied.end(), 1) == mask.pixels.occupied.end())
    fail(values, values_path, "no pixel of the mask has a value in this range");
  return mask;
}

std::vector<Patch> read_patches(const Node& node, const std::string& path, double floor_friction) {
  if (!node.is_sequence()) fail(node, path, "expected a list of patches");
  std::vector<Patch> patches;
  for (std::size_t i = 0; i < node.items.size(); ++i) {
    const std::string item_path = path + "[" + std::to_string(i) + "]";
    MapReader reader(node.items[i], item_path);
    Patch patch;
    const Node& name = reader.required("name");
    patch.name = as_string(name, reader.child_path("name"));
    if (patch.name == "wall" || patch.name == "free" || patch.name == "goal" || patch.name == "start") {
      fail(name, reader.child_path("name"), "'" + patch.name + "' is reserved");
    }
    for (const Patch& other : patches) {
      if (other.name == patch.name)
        fail(name, reader.child_path("name"), "duplicate patch name '" + patch.name + "'");
    }
    if (std::optional<Region> region = read_region(reader)) patch.region = std::move(*region);
    if (const Node* mask = reader.optional("mask"))
      patch.mask = read_patch_mask(*mask, reader.child_path("mask"));
    patch.friction = reader.number("friction", floor_friction, non_negative);
    patch.cost_rate = reader.number("cost_rate", patch.cost_rate, reward_term);
    if (const Node* slip = reader.optional("slip"))
      patch.slip = as_number(*slip, reader.child_path("slip"), unit_interval);
    patch.entry_cost = reader.number("entry_cost", patch.entry_cost, reward_term);
    patch.reset_to_start = reader.boolean("reset_to_start", patch.reset_to_start);
    reader.finish();
    patches.push_back(std::move(patch));
  }
  return patches;
}

struct WorldParse {
  WorldConfig world;
  std::optional<AsciiMap> ascii;
};

WorldParse read_world(const Node& node) {
  MapReader reader(node, "world");
  WorldParse parse;
  WorldConfig& world = parse.world;

  if (const Node* ground = reader.optional("ground")) {
    MapReader ground_reader(*ground, "world.ground");
    world.ground.friction = ground_reader.number("friction", world.ground.friction, non_negative);
    if (const Node* patches = ground_reader.optional("patches")) {
      world.ground.patches = read_patches(*patches, "world.ground.patches", world.ground.friction);
    }
    ground_reader.finish();
  }

  const Node* map = reader.optional("map");
  const Node* ascii = reader.optional("ascii");
  if (map != nullptr && ascii != nullptr)
    fail(*ascii, "world.ascii", "give either world.map or world.ascii, not both");
  world.unknown = reader.choice("unknown", world.unknown, unknown_policy_names);
  world.occupancy = reader.choice("occupancy", world.occupancy, occupancy_rule_names);
  if (map != nullptr) {
    const OccupancyGrid grid = load_ros_map(*map, "world.map");
    const bool unknown_is_wall = world.unknown == UnknownPolicy::wall;
    // Nav2's static layer: 100 is lethal; -1 is unknown; the values between are costs a robot may cross.
    world.raster = grid.select(
        [&](int v) {
          if (v >= occupancy_occupied) return raster_occupied;
          return v == occupancy_unknown && unknown_is_wall ? raster_unknown : std::uint8_t{0};
        },
        unknown_is_wall);
    world.map_file = grid.file;
  }
  if (const Node* keepout = reader.optional("keepout")) {
    const OccupancyGrid grid = load_ros_map(*keepout, "world.keepout");
    world.keepout = grid.select([](int v) { return v >= occupancy_occupied ? raster_occupied : 0; }, false);
    world.keepout_file = grid.file;
  }
  if (ascii != nullptr) {
    std::vector<std::string> names;
    for (const Patch& p : world.ground.patches) names.push_back(p.name);
    parse.ascii = parse_ascii_map(*ascii, "world.ascii", names);
    world.raster = parse.ascii->raster;
    for (Patch& patch : world.ground.patches) {
      const auto cells = parse.ascii->patch_cells.find(patch.name);
      if (cells != parse.ascii->patch_cells.end()) {
        patch.region.rects.insert(patch.region.rects.end(), cells->second.begin(), cells->second.end());
      }
    }
  }
  for (std::size_t i = 0; i < world.ground.patches.size(); ++i) {
    if (world.ground.patches[i].region.empty() && !world.ground.patches[i].mask) {
      fail(node.find("ground")->find("patches")->items[i], "world.ground.patches[" + std::to_string(i) + "]",
           "the patch has no rect, polygon, circle or mask, and no ascii map cell names it");
    }
  }

  const Node* bounds = reader.optional("bounds");
  if (bounds != nullptr) {
    world.bounds = as_rect(*bounds, "world.bounds");
  } else if (world.raster) {
    world.bounds = world.raster->extent();
  } else {
    fail(node, "world.bounds", "required key is missing (no map or ascii map gives the bounds)");
  }
  if (world.bounds.width() > max_world_extent || world.bounds.height() > max_world_extent) {
    fail(bounds != nullptr ? *bounds : node, "world.bounds",
         "the world is " + std::to_string(world.bounds.width()) + " m x " +
             std::to_string(world.bounds.height()) + " m, above the limit of " +
             std::to_string(static_cast<long long>(max_world_extent)) + " m a side");
  }

  if (const Node* walls = reader.optional("walls")) {
    if (!walls->is_sequence()) fail(*walls, "world.walls", "expected a list of walls");
    for (std::size_t i = 0; i < walls->items.size(); ++i) {
      std::optional<WallSegment> segment;
      world.walls.push_back(read_wall(walls->items[i], "world.walls[" + std::to_string(i) + "]", segment));
      world.wall_segments.push_back(segment);
    }
  }
  reader.finish();
  return parse;
}

DiscretisationConfig read_discretisation(const Node* node, const PhysicsConfig& physics,
                                         const RobotConfig& robot) {
  DiscretisationConfig d;
  // A differential drive's S needs its orientation: absent, headings is default_differential_headings.
  if (robot.drive == Drive::differential) d.headings = default_differential_headings;
  if (node == nullptr) return d;
  MapReader reader(*node, "discretisation");
  d.lattice = reader.choice("lattice", d.lattice, lattice_names);
  if (const Node* cells = reader.optional("cells")) {
    if (!cells->is_sequence() || cells->items.size() != 2) {
      fail(*cells, "discretisation.cells", "expected [columns, rows]");
    }
    const Range count{1, 10000};
    d.cols = static_cast<int>(as_integer(cells->items[0], "discretisation.cells[0]", count));
    d.rows = static_cast<int>(as_integer(cells->items[1], "discretisation.cells[1]", count));
    const long long total = static_cast<long long>(d.cols) * d.rows;
    if (total > max_lattice_cells) {
      fail(*cells, "discretisation.cells",
           std::to_string(d.cols) + " x " + std::to_string(d.rows) + " = " + std::to_string(total) +
               " cells exceed the limit of " + std::to_string(max_lattice_cells) + " (about " +
               std::to_string(total * bytes_per_lattice_cell / (1024 * 1024)) + " MB at " +
               std::to_string(bytes_per_lattice_cell) + " bytes per cell)");
    }
  }
  d.hold = reader.choice("hold", d.hold, hold_names);
  const Range at_least_dt{physics.dt, 1e308};
  d.interval = reader.number("interval", d.interval, at_least_dt);
  d.max_interval = reader.number("max_interval", d.max_interval, at_least_dt);
  if (const Node* headings = reader.optional("headings")) {
    d.headings =
        static_cast<int>(as_integer(*headings, "discretisation.headings", Range{1, double(max_headings)}));
  }
  d.rest_speed = reader.number("rest_speed", d.rest_speed, Range{0, 1e308});
  reader.finish();
  return d;
}

// A schedule; `paper` is the decay that `decay: auto` stretches over the run (none: auto is refused).
ScheduleConfig read_schedule(const Node* node, const std::string& path, ScheduleConfig fallback,
                             Range initial_range, std::optional<double> paper = std::nullopt) {
  if (node == nullptr) return fallback;
  MapReader reader(*node, path);
  ScheduleConfig s = fallback;
  s.initial = reader.number("initial", fallback.initial, initial_range);
  if (const Node* decay = reader.optional("decay"); decay != nullptr) {
    if (paper && decay->is_scalar() && decay->scalar == "auto") {
      s.decay = *paper;
      s.over_run = true;
    } else {
      s.decay = as_number(*decay, path + ".decay", half_open_unit);
      s.over_run = false;
    }
  }
  reader.finish();
  return s;
}

// A list of fractions in [-1, 1], at least one, at most 16, none twice: a differential drive's speeds or
// turn rates.
std::vector<double> read_fractions(const Node& node, const std::string& path) {
  if (!node.is_sequence() || node.items.empty() || node.items.size() > 16)
    fail(node, path, "must be a list of 1 to 16 numbers in [-1, 1]");
  std::vector<double> values;
  for (std::size_t i = 0; i < node.items.size(); ++i) {
    const std::string item = path + "[" + std::to_string(i) + "]";
    const double v = as_number(node.items[i], item, unit_interval_signed);
    if (std::find(values.begin(), values.end(), v) != values.end())
      fail(node.items[i], item, "is given twice");
    values.push_back(v);
  }
  return values;
}

RobotConfig read_robot(const Node& node) {
  RobotConfig robot;
  MapReader r(node, "robot");
  // A preset's published figures are the defaults of the keys below, which may still change them.
  robot.preset = r.choice("preset", robot.preset, robot_preset_names);
  const PresetFigures figures = preset_figures(robot.preset);
  robot.radius = r.number("radius", figures.radius, robot_radius_range);
  robot.mass = r.number("mass", figures.mass, robot_mass_range);
  robot.speed = r.number("speed", figures.speed, robot_speed_range);
  robot.direction_noise = r.number("direction_noise", robot.direction_noise, non_negative);
  robot.command = r.choice("command", robot.command, robot_command_names);
  robot.drive = r.choice("drive", robot.preset == RobotPreset::none ? Drive::holonomic : Drive::differential,
                         drive_names);
  robot.turn_rate = r.number("turn_rate", figures.turn_rate, Range{0.0, 100.0, true, false});
  robot.acceleration = r.number("acceleration", figures.acceleration, Range{0.0, 1e4});
  robot.angular_acceleration =
      r.number("angular_acceleration", figures.angular_acceleration, Range{0.0, 1e4});
  if (const Node* commands = r.optional("commands")) {
    MapReader c(*commands, "robot.commands");
    if (const Node* speeds = c.optional("speeds"))
      robot.commands.speeds = read_fractions(*speeds, "robot.commands.speeds");
    if (const Node* rates = c.optional("turn_rates"))
      robot.commands.turn_rates = read_fractions(*rates, "robot.commands.turn_rates");
    c.finish();
    const bool moves = std::any_of(robot.commands.speeds.begin(), robot.commands.speeds.end(),
                                   [](double v) { return v != 0.0; }) ||
                       std::any_of(robot.commands.turn_rates.begin(), robot.commands.turn_rates.end(),
                                   [](double w) { return w != 0.0; });
    if (!moves) fail(*commands, "robot.commands", "holds no command that moves the robot");
  }
  r.finish();
  if (robot.drive == Drive::holonomic && robot.preset != RobotPreset::none)
    fail(*r.optional("drive"), "robot.drive", "a preset is a differential drive");
  return robot;
}

LearningConfig read_learning(const Node* node) {
  LearningConfig l;
  if (node == nullptr) return l;
  MapReader reader(*node, "learning");
  // A name of the learner registry, which lives a layer above: checked by experiment::load_scenarios.
  if (const Node* algorithm = reader.optional("algorithm"))
    l.algorithm = as_string(*algorithm, "learning.algorithm");
  l.gamma = reader.number("gamma", l.gamma, half_open_unit);
  if (const Node* unit = reader.optional("time_unit");
      unit != nullptr && !(unit->is_scalar() && unit->scalar == "auto")) {
    l.time_unit = as_number(*unit, "learning.time_unit", positive);
  }
  l.alpha = read_schedule(reader.optional("alpha"), "learning.alpha", l.alpha, half_open_unit,
                          LearningConfig{}.alpha.decay);
  l.epsilon = read_schedule(reader.optional("epsilon"), "learning.epsilon", l.epsilon, unit_interval,
                            LearningConfig{}.epsilon.decay);
  if (const Node* flow = reader.optional("flow")) {
    MapReader f(*flow, "learning.flow");
    l.flow.n_min = f.number("n_min", l.flow.n_min, positive);
    l.flow.source = f.choice("source", l.flow.source, flow_source_names);
    l.flow.learn_steps = f.integer("learn_steps", l.flow.learn_steps, Range{1, 1e12});
    l.flow.file = f.string("file", "");
    if (const Node* file = flow->find("file"); file != nullptr && file->is_scalar() && !l.flow.file.empty()) {
      const std::filesystem::path path(l.flow.file);
      if (path.is_relative())
        l.flow.file = (std::filesystem::path(file->where.file).parent_path() / path).string();
    }
    l.flow.gamma = f.number("gamma", l.flow.gamma, half_open_unit);
    if (const Node* alpha = f.optional("alpha")) {
      if (alpha->is_scalar() && alpha->scalar == "visits") {
        l.flow.alpha.reset();
      } else {
        l.flow.alpha = read_schedule(alpha, "learning.flow.alpha", *l.flow.alpha, half_open_unit);
      }
    }
    l.flow.online_epsilon = f.number("online_epsilon", l.flow.online_epsilon, positive);
    if (const Node* margin = f.optional("margin");
        margin != nullptr && !(margin->is_scalar() && margin->scalar == "auto")) {
      l.flow.margin = as_number(*margin, "learning.flow.margin", Range{0.0, 10.0, false, false});
    }
    f.finish();
    if (l.flow.source == FlowSource::file && l.flow.file.empty()) {
      fail(*flow, "learning.flow.file", "required when learning.flow.source is file");
    }
    if (l.flow.source == FlowSource::file) {
      try {
        core::check_regular_file(l.flow.file, std::numeric_limits<long long>::max());
      } catch (const std::runtime_error& e) {
        fail(*flow->find("file"), "learning.flow.file", e.what());
      }
    }
  }
  if (const Node* cfq = reader.optional("cfq")) {
    MapReader c(*cfq, "learning.cfq");
    l.cfq.pi_tf = c.choice("pi_tf", l.cfq.pi_tf, pi_tf_rule_names);
    l.cfq.check_entry = c.boolean("check_entry", l.cfq.check_entry);
    l.cfq.flow_only_in_rtf = c.boolean("flow_only_in_rtf", l.cfq.flow_only_in_rtf);
    l.cfq.guard = c.boolean("guard", l.cfq.guard);
    if (const Node* timeout = c.optional("macro_timeout");
        timeout != nullptr && !(timeout->is_scalar() && timeout->scalar == "auto")) {
      l.cfq.macro_timeout = as_integer(*timeout, "learning.cfq.macro_timeout", Range{0, 1e12});
    }
    l.cfq.release = c.choice("release", l.cfq.release, release_rule_names);
    if (const Node* distance = c.optional("release_distance");
        distance != nullptr && !(distance->is_scalar() && distance->scalar == "auto")) {
      l.cfq.release_distance = as_number(*distance, "learning.cfq.release_distance", positive);
    }
    l.cfq.flow_exit = c.choice("flow_exit", l.cfq.flow_exit, flow_exit_names);
    l.cfq.entry_direction = c.choice("entry_direction", l.cfq.entry_direction, entry_direction_names);
    l.cfq.entry_choice = c.choice("entry_choice", l.cfq.entry_choice, entry_choice_names);
    l.cfq.inner_product = c.choice("inner_product", l.cfq.inner_product, inner_product_names);
    l.cfq.repeat_entry = c.choice("repeat_entry", l.cfq.repeat_entry, repeat_entry_names);
    l.cfq.replay = static_cast<int>(c.integer("replay", l.cfq.replay, Range{0, 100}));
    l.cfq.planning = c.choice("planning", l.cfq.planning, macro_planning_names);
    c.finish();
  }
  reader.finish();
  return l;
}

// The blocks of a run's curve (experiment.episodes / experiment.block), each kept in memory per run.
constexpr long long max_blocks = 1'000'000;

ExperimentConfig read_experiment(const Node* node) {
  ExperimentConfig e;
  if (node == nullptr) return e;
  MapReader reader(*node, "experiment");
  const Range count{1, 1e12};
  e.runs = static_cast<int>(reader.integer("runs", e.runs, Range{1, 1e6}));
  e.episodes = reader.integer("episodes", e.episodes, count);
  e.block = static_cast<int>(reader.integer("block", e.block, Range{1, 1e6}));
  e.max_steps = reader.integer("max_steps", e.max_steps, count);
  e.final_window = static_cast<int>(reader.integer("final_window", e.final_window, Range{1, 1e9}));
  // Greedy episodes of the learnt policy per run: at 10^5 a share's standard error is below 0.16 %, and 10^9
  // ran for hours (issue 32).
  e.evaluation = static_cast<int>(reader.integer("evaluation", e.evaluation, Range{0, 1e5}));
  if (const Node* stuck = reader.optional("stuck_time");
      stuck != nullptr && !(stuck->is_scalar() && stuck->scalar == "auto")) {
    e.stuck_time = as_number(*stuck, "experiment.stuck_time", Range{0.0, 1e12, true, false});
  }
  e.threads = static_cast<int>(reader.integer("threads", e.threads, Range{0, max_threads}));
  // Each block's means are kept per run for the curves: 10^6 blocks take about 150 MB a run; episodes 10^12
  // at block 1 asked for 150 TB as the run went on (issue 32).
  if (const long long blocks = (e.episodes + e.block - 1) / e.block; blocks > max_blocks) {
    const Node* block = reader.optional("block");
    const Node* episodes = reader.optional("episodes");
    const Node& at = block != nullptr ? *block : episodes != nullptr ? *episodes : *node;
    fail(at, block != nullptr ? "experiment.block" : "experiment.episodes",
         std::to_string(e.episodes) + " episodes in blocks of " + std::to_string(e.block) + " are " +
             std::to_string(blocks) + " blocks a run, above the limit of " + std::to_string(max_blocks) +
             ": raise experiment.block");
  }
  if (const Node* reference = reader.optional("reference")) {
    MapReader r(*reference, "experiment.reference");
    e.reference.optimal = r.boolean("optimal", e.reference.optimal);
    if (const Node* best_q = r.optional("best_q");
        best_q != nullptr && !(best_q->is_scalar() && best_q->scalar == "false")) {
      MapReader b(*best_q, "experiment.reference.best_q");
      BestQConfig config;
      config.episodes = b.integer("episodes", config.episodes, count);
      config.eval_episodes = b.integer("eval_episodes", config.eval_episodes, count);
      b.finish();
      e.reference.best_q = config;
    }
    r.finish();
  }
  reader.finish();
  return e;
}

MacroStatesConfig read_macro_states(const Node* node, const std::string& base_file) {
  MacroStatesConfig m;
  if (node == nullptr) return m;
  MapReader reader(*node, "macro_states");
  const Node* uniform = reader.optional("uniform");
  const Node* rects = reader.optional("rects");
  const Node* labels = reader.optional("labels");
  const Node* automatic = reader.optional("auto");
  reader.finish();
  if ((uniform != nullptr) + (rects != nullptr) + (labels != nullptr) + (automatic != nullptr) != 1) {
    fail(*node, "macro_states", "give exactly one of uniform, rects, labels and auto");
  }
  if (automatic != nullptr) {
    m.kind = MacroKind::automatic;
    MapReader a(*automatic, "macro_states.auto");
    if (const Node* target = a.optional("target");
        target != nullptr && !(target->is_scalar() && target->scalar == "auto")) {
      m.auto_target = static_cast<int>(as_integer(*target, "macro_states.auto.target", Range{1, 1e6}));
      m.auto_target_from_run = false;
    }
    m.auto_method = a.choice("method", m.auto_method, auto_method_names);
    m.auto_split_goal = a.boolean("split_goal", m.auto_split_goal);
    a.finish();
    return m;
  }
  if (uniform != nullptr) {
    if (!uniform->is_sequence() || uniform->items.size() != 2)
      fail(*uniform, "macro_states.uniform", "expected [columns, rows]");
    m.blocks_x = static_cast<int>(as_integer(uniform->items[0], "macro_states.uniform[0]", Range{1, 1e6}));
    m.blocks_y = static_cast<int>(as_integer(uniform->items[1], "macro_states.uniform[1]", Range{1, 1e6}));
    return m;
  }
  if (rects != nullptr) {
    m.kind = MacroKind::rects;
    if (!rects->is_sequence() || rects->items.empty())
      fail(*rects, "macro_states.rects", "expected a list of rects");
    for (std::size_t i = 0; i < rects->items.size(); ++i) {
      m.rects.push_back(as_rect(rects->items[i], "macro_states.rects[" + std::to_string(i) + "]"));
    }
    return m;
  }
  m.kind = MacroKind::labels;
  const std::string name = as_string(*labels, "macro_states.labels");
  std::filesystem::path path(name);
  if (path.is_relative())
    path = std::filesystem::path(labels->where.file.empty() ? base_file : labels->where.file).parent_path() /
           path;
  m.labels_file = std::filesystem::absolute(path).lexically_normal().string();
  GreyImage image;
  try {
    image = read_pgm(path);
  } catch (const std::runtime_error& e) {
    fail(*labels, "macro_states.labels", e.what());
  }
  if (image.max_value > 255) fail(*labels, "macro_states.labels", "label images must be 8-bit");
  m.labels.width = image.width;
  m.labels.height = image.height;
  m.labels.levels.assign(image.pixels.begin(), image.pixels.end());
  return m;
}

}  // namespace

// Every key of a document read and range-checked; what needs the lattice is checked by the front door
// (experiment/load.cpp).
Scenario parse_scenario(const Node& document) {
  MapReader top(document, "");
  Scenario s;
  s.source_file = document.where.file;
  s.name = as_string(top.required("name"), "name");
  check_name(top.required("name"), "name", s.name);
  s.variant = top.string("variant", s.name);
  s.seed = static_cast<std::uint64_t>(top.integer("seed", static_cast<long long>(s.seed), Range{0, 9.2e18}));

  WorldParse world = read_world(top.required("world"));
  s.world = std::move(world.world);

  if (const Node* robot = top.optional("robot")) s.robot = read_robot(*robot);
  if (const Node* physics = top.optional("physics")) {
    MapReader p(*physics, "physics");
    PhysicsConfig& physics_config = s.physics;
    // A name of the backend registry, which lives a layer above: checked by experiment::load_scenarios.
    physics_config.backend = p.string("backend", physics_config.backend);
    physics_config.dt = p.number("dt", physics_config.dt, Range{0.0, 0.1, true, false});
    const Range iterations{1, 100};
    physics_config.velocity_iterations =
        static_cast<int>(p.integer("velocity_iterations", physics_config.velocity_iterations, iterations));
    physics_config.position_iterations =
        static_cast<int>(p.integer("position_iterations", physics_config.position_iterations, iterations));
    physics_config.slip = p.number("slip", physics_config.slip, unit_interval);
    physics_config.gravity = p.number("gravity", physics_config.gravity, positive);
    p.finish();
  }
  s.discretisation = read_discretisation(top.optional("discretisation"), s.physics, s.robot);
  s.macro_states = read_macro_states(top.optional("macro_states"), s.source_file);

  if (const Node* goal = top.optional("goal")) {
    MapReader g(*goal, "goal");
    std::optional<Region> region = read_region(g);
    g.finish();
    if (!region) fail(*goal, "goal", "give a rect, rects, polygon, polygons, circle or circles");
    s.goal = std::move(*region);
  } else if (world.ascii && !world.ascii->goal_cells.empty()) {
    s.goal.rects = world.ascii->goal_cells;
  } else {
    fail(document, "goal", "required key is missing (and no ascii map cell is a goal)");
  }

  if (const Node* start = top.optional("start")) {
    MapReader st(*start, "start");
    const Node* random = st.optional("random");
    const Node* points = st.optional("points");
    st.finish();
    if (random != nullptr && points != nullptr)
      fail(*start, "start",
           "give either random or points, not both (where an included file or --set gives the other, null "
           "removes it: --set start.random=null beside start.points)");
    if (random != nullptr) (void)as_choice(*random, "start.random", {"free"});
    if (points != nullptr) {
      if (!points->is_sequence() || points->items.empty())
        fail(*points, "start.points", "expected a list of [x, y] points");
      s.start.random_free = false;
      for (std::size_t i = 0; i < points->items.size(); ++i) {
        s.start.points.push_back(as_point(points->items[i], "start.points[" + std::to_string(i) + "]"));
      }
    }
  } else if (world.ascii && !world.ascii->start_points.empty()) {
    s.start.random_free = false;
    s.start.points = world.ascii->start_points;
  }

  if (const Node* reward = top.optional("reward")) {
    MapReader r(*reward, "reward");
    s.reward.time_cost = r.number("time_cost", s.reward.time_cost, reward_term);
    s.reward.collision_cost = r.number("collision_cost", s.reward.collision_cost, reward_term);
    s.reward.goal_reward = r.number("goal_reward", s.reward.goal_reward, signed_reward_term);
    r.finish();
  }
  s.learning = read_learning(top.optional("learning"));
  s.experiment = read_experiment(top.optional("experiment"));
  if (s.macro_states.auto_target_from_run) {
    s.macro_states.auto_target = automatic_macro_target(s.experiment.episodes);
  }
  if (const Node* output = top.optional("output")) {
    MapReader o(*output, "output");
    s.output.dir = o.string("dir", default_output_dir(s.name));
    s.output.plots = o.boolean("plots", s.output.plots);
    s.output.episodes = o.boolean("episodes", s.output.episodes);
    s.output.last_decisions =
        static_cast<int>(o.integer("last_decisions", s.output.last_decisions, Range{0, 100'000}));
    s.output.cache = o.string("cache", s.output.cache);
    o.finish();
  } else {
    s.output.dir = default_output_dir(s.name);
  }
  (void)top.optional("variants");  // expanded before parsing
  top.finish();
  return s;
}

}  // namespace cfq::scenario
