#include "cfq/experiment/load.hpp"

#include <sstream>

#include "cfq/discretisation/free_space.hpp"
#include "cfq/discretisation/lattice.hpp"
#include "cfq/discretisation/macro_states.hpp"
#include "cfq/learning/compulsory_flow.hpp"
#include "cfq/learning/learners.hpp"
#include "cfq/learning/make_agent.hpp"
#include "cfq/scenario/loader.hpp"
#include "cfq/scenario/maps.hpp"
#include "cfq/scenario/reader.hpp"
#include "cfq/scenario/variant_documents.hpp"
#include "cfq/scenario/variant_selection.hpp"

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
  if (s.robot.drive == scenario::Drive::differential) {
    // A differential drive's heading is its orientation, on any backend; it needs a few sectors to say where
    // the robot faces.
    if (s.discretisation.headings >= 4) return;
    const Node* d = document.find("discretisation");
    fail(d != nullptr && d->find("headings") != nullptr ? *d->find("headings") : *document.find("robot"),
         "discretisation.headings",
         "a differential drive needs at least 4 orientation sectors, got " +
             std::to_string(s.discretisation.headings));
  }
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

std::string no_room_text(const Scenario& s) {
  std::ostringstream radius;
  radius << s.robot.radius;
  return "no room for the robot's disc (robot.radius " + radius.str() + " m)";
}

[[noreturn]] void fail_empty_goal(const Scenario& s, const Node& document,
                                  const discretisation::Lattice& lattice);

// Why no cell can start an episode (world::Layout refused the scenario): the goal, else the starts, at their
// place. Only on this error path are the lattice and free space built apart from the layout.
[[noreturn]] void explain_no_start(const Scenario& s, const Node& document,
                                   const world::BackendTraits& traits, const std::string& layout_error) {
  const discretisation::Lattice lattice = discretisation::Lattice::from(s);
  const discretisation::FreeSpace map_space(lattice, s.world);
  std::vector<int> goal_cells;
  for (int cell = 0; cell < lattice.num_cells(); ++cell) {
    if (map_space.is_free(cell) && s.goal.contains(lattice.centre(cell))) goal_cells.push_back(cell);
  }
  if (goal_cells.empty()) fail_empty_goal(s, document, lattice);
  const std::vector<int> distance = map_space.distances_to(goal_cells);
  bool any = false;
  for (int cell = 0; cell < lattice.num_cells() && !any; ++cell) {
    any = distance[cell] > 0 && !s.goal.contains(lattice.centre(cell));
  }
  const Node* start = document.find("start");
  if (!any)
    fail(start != nullptr ? *start : document, "start", "no free cell outside the goal reaches the goal");
  if (traits.robot_extent) {
    const Node* robot = document.find("robot");
    const Node* radius = robot != nullptr ? robot->find("radius") : nullptr;
    fail(radius != nullptr ? *radius : document, "robot.radius",
         no_room_text(s) + " at any free cell that reaches the goal: the world is too narrow for it");
  }
  fail(start != nullptr ? *start : document, "start", layout_error);
}

// The goal holds no free cell centre: outside the bounds or between centres, in unknown space, or in walls.
[[noreturn]] void fail_empty_goal(const Scenario& s, const Node& document,
                                  const discretisation::Lattice& lattice) {
  const Node* goal_node = document.find("goal");
  const Node& where = goal_node != nullptr ? *goal_node : document;
  bool any_cell = false;
  bool unknown = false;
  for (int cell = 0; cell < lattice.num_cells(); ++cell) {
    const Vec2 c = lattice.centre(cell);
    if (!s.goal.contains(c)) continue;
    any_cell = true;
    unknown = unknown || (s.world.raster && s.world.raster->value_at(c) == raster_unknown);
  }
  if (!any_cell)
    fail(where, "goal", "the goal holds no cell centre: it lies outside the world bounds or between centres");
  fail(where, "goal",
       unknown
           ? "the goal lies in unknown space of the map (world.unknown: wall): it holds no free cell centre"
           : "the goal lies inside walls: it holds no free cell centre");
}

// Each start point, at its place in the file (an ascii map's S cells at the map).
void check_start_points(const Scenario& s, const Node& document, const world::Layout& layout) {
  const discretisation::Lattice& lattice = layout.lattice();
  const Node* points = document.find("start") ? document.find("start")->find("points") : nullptr;
  const Node* world = document.find("world");
  const Node* ascii_node = world != nullptr ? world->find("ascii") : nullptr;
  for (std::size_t i = 0; i < s.start.points.size(); ++i) {
    const Node& where = points != nullptr && i < points->items.size() ? points->items[i]
                        : ascii_node != nullptr                       ? *ascii_node
                                                                      : document;
    const std::string path = "start.points[" + std::to_string(i) + "]";
    const int cell = lattice.cell_of(s.start.points[i]);
    if (cell < 0) fail(where, path, "the start point is outside the world bounds");
    const bool reaches = layout.free_space().is_free(cell);
    if (!reaches && !layout.is_cut_off(cell)) fail(where, path, "the start point is inside a wall");
    if (layout.is_goal_cell(cell)) fail(where, path, "the start point is inside the goal");
    if (!reaches) fail(where, path, "the goal cannot be reached from this start point");
    if (!layout.has_room_for_robot(s.start.points[i]))
      fail(where, path, no_room_text(s) + " at this start point: it would begin touching a wall");
  }
}

// The macro-states of the task's space, as the runner uses them; a partition that cannot be made is refused
// at macro_states' first key.
std::shared_ptr<const discretisation::MacroStates> checked_macro_states(const Scenario& s,
                                                                        const Node& document,
                                                                        const world::Layout& layout) {
  const Node* macro_node = document.find("macro_states");
  const int free_cells = layout.free_space().free_count();
  if (s.macro_states.kind == MacroKind::automatic && !s.macro_states.auto_target_from_run &&
      s.macro_states.auto_target > free_cells) {
    const Node* target = macro_node->find("auto")->find("target");
    fail(target != nullptr ? *target : *macro_node->find("auto"), "macro_states.auto.target",
         "must not exceed the " + std::to_string(free_cells) + " free cells that reach the goal, got " +
             std::to_string(s.macro_states.auto_target));
  }
  try {
    return build_macro_states(layout);
  } catch (const discretisation::PartitionError& e) {
    const bool keyed = macro_node != nullptr && !macro_node->entries.empty();
    fail(keyed ? macro_node->entries.front().value : document,
         keyed ? "macro_states." + macro_node->entries.front().key : "macro_states", e.what());
  }
}

// The checks that need the spaces, made on the spaces the runner will use: the goal, the starts, a flow file
// and the macro-states.
Space checked_space(const Scenario& s, const Node& document, const world::BackendRegistry& backends,
                    const world::Backend& backend) {
  std::shared_ptr<const world::Layout> layout;
  try {
    layout = std::make_shared<const world::Layout>(s, backends);
  } catch (const std::invalid_argument& e) {
    explain_no_start(s, document, backend.traits, e.what());
  }
  if (layout->goal_cells().empty()) fail_empty_goal(s, document, layout->lattice());
  if (!s.start.random_free) check_start_points(s, document, *layout);
  if (s.learning.flow.source == FlowSource::file) {
    const std::string problem =
        learning::CompulsoryFlow::file_problem(s.learning.flow.file, *layout, layout->map_digest());
    if (!problem.empty())
      fail(*document.find("learning")->find("flow")->find("file"), "learning.flow.file", problem);
  }
  Space space;
  space.macro_states = checked_macro_states(s, document, *layout);
  space.layout = std::move(layout);
  return space;
}

Scenario checked_scenario(const Node& document, const world::BackendRegistry& backends, Space& space) {
  check_learner(document);
  Scenario s = scenario::parse_scenario(document);
  const world::Backend& backend = checked_backend(document, s, backends);
  check_headings(document, s, backend);
  check_decision_length(document, s, backend.traits);
  check_wall_boxes(document, s, backend.traits);
  space = checked_space(s, document, backends, backend);
  return s;
}

}  // namespace

Scenario load_scenario(const Node& document, const world::BackendRegistry& backends, Spaces* spaces) {
  Space space;
  Scenario s = checked_scenario(document, backends, space);
  if (spaces != nullptr) spaces->keep(s, std::move(space));
  return s;
}

std::vector<Scenario> load_scenarios(const std::filesystem::path& file,
                                     const std::vector<std::string>& overrides,
                                     const world::BackendRegistry& backends, Spaces* spaces) {
  std::vector<Scenario> scenarios;
  for (scenario::VariantDocument& v : scenario::variant_documents(file, overrides)) {
    Space space;
    scenarios.push_back(checked_scenario(v.document, backends, space));
    scenarios.back().sweep = std::move(v.sweep);
    // Kept under the scenario as returned, its sweep point included; dropped at once when not asked for.
    if (spaces != nullptr) spaces->keep(scenarios.back(), std::move(space));
  }
  return scenarios;
}

std::vector<Space> load_spaces(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                               const world::BackendRegistry& backends) {
  Spaces spaces;
  std::vector<Space> ordered;
  for (const Scenario& s : load_scenarios(file, overrides, backends, &spaces))
    ordered.push_back(*spaces.find(s));
  return ordered;
}

std::vector<Space> load_spaces(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                               const std::vector<std::string>& variants) {
  Spaces spaces;
  std::vector<Space> ordered;
  for (const Scenario& s : scenario::select_variants(
           load_scenarios(file, overrides, world::builtin_backends(), &spaces), variants, file))
    ordered.push_back(*spaces.find(s));
  return ordered;
}

}  // namespace cfq::experiment
