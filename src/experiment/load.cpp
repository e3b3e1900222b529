#include "cfq/experiment/load.hpp"

#include <sstream>

#include "cfq/discretisation/free_space.hpp"
#include "cfq/discretisation/lattice.hpp"
#include "cfq/discretisation/macro_states.hpp"
#include "cfq/learning/compulsory_flow.hpp"
#include "cfq/learning/learners.hpp"
#include "cfq/scenario/loader.hpp"
#include "cfq/scenario/maps.hpp"
#include "cfq/scenario/reader.hpp"
#include "cfq/scenario/variant_documents.hpp"

namespace cfq::experiment {

namespace {

using scenario::DiscretisationConfig;
using scenario::fail;
using scenario::FlowSource;
using scenario::Hold;
using scenario::MacroKind;
using scenario::max_physics_steps_per_decision;
using scenario::max_wall_boxes;
using scenario::merged_rects;
using scenario::Node;
using scenario::Raster;
using scenario::raster_unknown;
using scenario::Scenario;
using scenario::Vec2;

// A backend with wall bodies (Box2D) gets one box for every merged rectangle of a map's walls: counted before
// it is built, so that a map of speckles (a checkerboard: one box per pixel) is refused at the check rather
// than exhausting memory.
void check_wall_boxes(const Node& document, const Scenario& s, const world::BackendTraits& traits) {
  if (!traits.wall_bodies) return;
  long long boxes = static_cast<long long>(s.world.walls.size());
  for (const Raster* raster : s.world.rasters()) {
    if (raster != nullptr) boxes += static_cast<long long>(merged_rects(*raster).size());
  }
  if (boxes <= max_wall_boxes) return;
  const Node* world = document.find("world");
  const Node* map = world != nullptr ? world->find("map") : nullptr;
  const Node* ascii = world != nullptr ? world->find("ascii") : nullptr;
  const Node& where = map != nullptr     ? *map
                      : ascii != nullptr ? *ascii
                      : world != nullptr ? *world
                                         : document;
  const std::string key = map != nullptr ? "world.map" : ascii != nullptr ? "world.ascii" : "world";
  fail(where, key,
       "the walls make " + std::to_string(boxes) + " Box2D boxes (about " +
           std::to_string(boxes * 800 / 1000000) + " MB), above the limit of " +
           std::to_string(max_wall_boxes) +
           ": the map is speckled (clean it, or coarsen its pixels), or use physics.backend: grid");
}

// The longest decision in physics steps, refused beyond max_physics_steps_per_decision where it is set: at
// the interval that makes it long, else at physics.dt (a tiny dt with the default intervals).
void check_decision_length(const Node& document, const Scenario& s, const world::BackendTraits& traits) {
  if (!traits.continuous_time) return;
  const DiscretisationConfig& d = s.discretisation;
  const bool fixed = d.hold == Hold::fixed;
  const double longest = fixed ? d.interval : d.max_interval;
  const double steps = longest / s.physics.dt;
  if (steps <= static_cast<double>(max_physics_steps_per_decision)) return;
  const char* interval_key = fixed ? "interval" : "max_interval";
  const Node* discretisation = document.find("discretisation");
  const Node* interval = discretisation != nullptr ? discretisation->find(interval_key) : nullptr;
  const Node* physics = document.find("physics");
  const Node* dt = physics != nullptr ? physics->find("dt") : nullptr;
  const bool at_dt = interval == nullptr && dt != nullptr;
  const Node& where = interval != nullptr ? *interval : at_dt ? *dt : document;
  std::ostringstream message;
  message << "a decision of up to " << longest << " s at physics.dt " << s.physics.dt << " s is " << steps
          << " physics steps (about " << steps * 8 / (1024 * 1024)
          << " MB of discount table and as many Box2D"
          << " steps per decision), above the limit of " << max_physics_steps_per_decision << ": "
          << (at_dt ? "raise physics.dt" : "lower it or raise physics.dt");
  fail(where, at_dt ? "physics.dt" : std::string("discretisation.") + interval_key, message.str());
}

// physics.backend names a backend of the registry (world/backends.hpp).
const world::Backend& checked_backend(const Node& document, const Scenario& s,
                                      const world::BackendRegistry& backends) {
  const Node* physics = document.find("physics");
  const Node* backend = physics != nullptr ? physics->find("backend") : nullptr;
  if (backend != nullptr) (void)scenario::as_choice(*backend, "physics.backend", backends.names());
  return backends.find(s.physics.backend);
}

// Headings bin the velocity's direction: a backend that moves cell to cell has none (every pose at rest).
void check_headings(const Node& document, const Scenario& s, const world::Backend& backend) {
  if (s.discretisation.headings <= 1 || backend.traits.has_velocity) return;
  fail(*document.find("discretisation")->find("headings"), "discretisation.headings",
       "the " + std::string(backend.name) +
           " world has no velocity; headings > 1 needs physics.backend: box2d");
}

// learning.algorithm names a learner of the registry (learning/learners.hpp).
void check_learner(const Node& document) {
  const Node* learning = document.find("learning");
  const Node* algorithm = learning != nullptr ? learning->find("algorithm") : nullptr;
  if (algorithm != nullptr)
    (void)scenario::as_choice(*algorithm, "learning.algorithm", learning::learner_names());
}

// Checks that need the lattice: the goal, the starts and the macro-states.
void check_against_lattice(const Scenario& s, const Node& document, const world::BackendTraits& traits) {
  const discretisation::Lattice lattice = discretisation::Lattice::from(s);
  const discretisation::FreeSpace map_space(lattice, s.world);
  const Node* goal_node = document.find("goal");
  const Node& goal_where = goal_node != nullptr ? *goal_node : document;

  std::vector<int> goal_cells;
  std::vector<char> in_goal(lattice.num_cells(), 0);
  for (int cell = 0; cell < lattice.num_cells(); ++cell) {
    if (map_space.is_free(cell) && s.goal.contains(lattice.centre(cell))) {
      goal_cells.push_back(cell);
      in_goal[cell] = 1;
    }
  }
  if (goal_cells.empty()) {
    bool any_cell = false;
    for (int cell = 0; cell < lattice.num_cells() && !any_cell; ++cell)
      any_cell = s.goal.contains(lattice.centre(cell));
    if (!any_cell)
      fail(goal_where, "goal",
           "the goal holds no cell centre: it lies outside the world bounds or between centres");
    bool unknown = false;
    for (int cell = 0; cell < lattice.num_cells() && !unknown; ++cell) {
      const Vec2 c = lattice.centre(cell);
      unknown = s.goal.contains(c) && s.world.raster && s.world.raster->value_at(c) == raster_unknown;
    }
    fail(goal_where, "goal",
         unknown
             ? "the goal lies in unknown space of the map (world.unknown: wall): it holds no free cell centre"
             : "the goal lies inside walls: it holds no free cell centre");
  }
  const std::vector<int> distance = map_space.distances_to(goal_cells);

  // On Box2D the robot is a disc: a start needs room for it (world::Layout's start cells).
  const bool disc = traits.robot_extent;
  const auto room_for_robot = [&](const Vec2& p) {
    return !disc || s.world.has_clearance(p, s.robot.radius);
  };
  std::ostringstream radius_text;
  radius_text << s.robot.radius;
  const std::string no_room = "no room for the robot's disc (robot.radius " + radius_text.str() + " m)";
  if (s.start.random_free) {
    bool any = false;
    bool any_with_room = false;
    for (int cell = 0; cell < lattice.num_cells() && !any_with_room; ++cell) {
      if (distance[cell] <= 0 || in_goal[cell]) continue;
      any = true;
      any_with_room = room_for_robot(lattice.centre(cell));
    }
    const Node* start = document.find("start");
    if (!any)
      fail(start != nullptr ? *start : document, "start", "no free cell outside the goal reaches the goal");
    if (!any_with_room) {
      const Node* robot = document.find("robot");
      const Node* radius = robot != nullptr ? robot->find("radius") : nullptr;
      fail(radius != nullptr ? *radius : document, "robot.radius",
           no_room + " at any free cell that reaches the goal: the world is too narrow for it");
    }
  } else {
    const Node* points = document.find("start") ? document.find("start")->find("points") : nullptr;
    for (std::size_t i = 0; i < s.start.points.size(); ++i) {
      // Points from an ascii map's S cells are reported at the map.
      const Node* world = document.find("world");
      const Node* ascii_node = world != nullptr ? world->find("ascii") : nullptr;
      const Node& where = points != nullptr && i < points->items.size() ? points->items[i]
                          : ascii_node != nullptr                       ? *ascii_node
                                                                        : document;
      const std::string path = "start.points[" + std::to_string(i) + "]";
      const int cell = lattice.cell_of(s.start.points[i]);
      if (cell < 0) fail(where, path, "the start point is outside the world bounds");
      if (!map_space.is_free(cell)) fail(where, path, "the start point is inside a wall");
      if (in_goal[cell]) fail(where, path, "the start point is inside the goal");
      if (distance[cell] < 0) fail(where, path, "the goal cannot be reached from this start point");
      if (!room_for_robot(s.start.points[i])) fail(where, path, no_room + " at this start point");
    }
  }

  if (s.learning.flow.source == FlowSource::file) {
    const std::string problem =
        learning::CompulsoryFlow::header_problem(s.learning.flow.file, lattice, map_space.digest());
    if (!problem.empty())
      fail(*document.find("learning")->find("flow")->find("file"), "learning.flow.file", problem);
  }

  // Macro-states partition the task's space, as world::Layout has it.
  const discretisation::FreeSpace free_space = map_space.reachable_from(goal_cells);
  const Node* macro_node = document.find("macro_states");
  if (s.macro_states.kind == MacroKind::automatic && !s.macro_states.auto_target_from_run &&
      s.macro_states.auto_target > free_space.free_count()) {
    const Node* target = macro_node->find("auto")->find("target");
    fail(target != nullptr ? *target : *macro_node->find("auto"), "macro_states.auto.target",
         "must not exceed the " + std::to_string(free_space.free_count()) +
             " free cells that reach the goal, got " + std::to_string(s.macro_states.auto_target));
  }
  try {
    (void)discretisation::MacroStates::build(lattice, free_space, s.macro_states, goal_cells);
  } catch (const discretisation::PartitionError& e) {
    const Node& where =
        macro_node != nullptr && !macro_node->entries.empty() ? macro_node->entries.front().value : document;
    const std::string key = macro_node != nullptr && !macro_node->entries.empty()
                                ? "macro_states." + macro_node->entries.front().key
                                : "macro_states";
    fail(where, key, e.what());
  }
}

}  // namespace

Scenario load_scenario(const Node& document, const world::BackendRegistry& backends) {
  check_learner(document);
  Scenario s = scenario::parse_scenario(document);
  const world::Backend& backend = checked_backend(document, s, backends);
  check_headings(document, s, backend);
  check_decision_length(document, s, backend.traits);
  check_wall_boxes(document, s, backend.traits);
  check_against_lattice(s, document, backend.traits);
  return s;
}

std::vector<Scenario> load_scenarios(const std::filesystem::path& file,
                                     const std::vector<std::string>& overrides,
                                     const world::BackendRegistry& backends) {
  std::vector<Scenario> scenarios;
  for (scenario::VariantDocument& v : scenario::variant_documents(file, overrides)) {
    scenarios.push_back(load_scenario(v.document, backends));
    scenarios.back().sweep = std::move(v.sweep);
  }
  return scenarios;
}

}  // namespace cfq::experiment
