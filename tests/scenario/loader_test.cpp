#include <catch2/catch.hpp>

#include "cfq/experiment/load.hpp"
#include "cfq/scenario/error.hpp"
#include "cfq/scenario/loader.hpp"
#include "support/temp_dir.hpp"

using Catch::Matchers::WithinAbs;
using cfq::experiment::load_scenarios;
using cfq::scenario::FlowSource;
using cfq::scenario::Hold;
using cfq::scenario::LatticeKind;
using cfq::scenario::MacroKind;
using cfq::scenario::merged_rects;
using cfq::scenario::Raster;
using cfq::scenario::Rect;
using cfq::scenario::Scenario;
using cfq::scenario::ScenarioError;
using cfq::scenario::Vec2;

namespace {

const char* const minimal = R"(name: tiny
world: {bounds: [0, 0, 10, 10]}
goal: {rect: [0, 9, 1, 10]}
)";

Scenario load_one(const std::filesystem::path& file, const std::vector<std::string>& overrides = {}) {
  const std::vector<Scenario> all = load_scenarios(file, overrides);
  REQUIRE(all.size() == 1);
  return all.front();
}

}  // namespace

TEST_CASE("defaults are filled when only the required keys are given", "[scenario][loader]") {
  cfq::test::TempDir dir;
  const Scenario s = load_one(dir.write("tiny.yaml", minimal));
  CHECK(s.name == "tiny");
  CHECK(s.variant == "tiny");
  CHECK(s.seed == 1);
  CHECK(s.world.ground.friction == 0.8);
  CHECK(s.world.walls.empty());
  CHECK_FALSE(s.world.raster.has_value());
  CHECK(s.start.random_free);
  CHECK(s.robot.radius == 0.15);
  CHECK(s.robot.mass == 5.0);
  CHECK(s.robot.speed == 1.0);
  CHECK(s.robot.direction_noise == 0.0);
  CHECK(s.physics.backend == "box2d");
  CHECK_THAT(s.physics.dt, WithinAbs(1.0 / 60.0, 1e-15));
  CHECK(s.physics.velocity_iterations == 8);
  CHECK(s.physics.position_iterations == 3);
  CHECK(s.physics.slip == 0.0);
  CHECK(s.discretisation.lattice == LatticeKind::square8);
  CHECK(s.discretisation.cols == 100);
  CHECK(s.discretisation.rows == 100);
  CHECK(s.discretisation.hold == Hold::until_transition);
  CHECK(s.discretisation.interval == 0.1);
  CHECK(s.discretisation.max_interval == 1.0);
  CHECK(s.macro_states.kind == MacroKind::uniform);
  CHECK(s.macro_states.blocks_x == 4);
  CHECK(s.macro_states.blocks_y == 4);
  CHECK(s.reward.time_cost == 1.0);
  CHECK(s.reward.collision_cost == 0.0);
  CHECK(s.reward.goal_reward == 0.0);
  CHECK(s.learning.algorithm == "cfq");
  CHECK(s.learning.gamma == 0.99);
  CHECK_FALSE(s.learning.time_unit.has_value());
  CHECK(s.learning.alpha.initial == 0.3);
  CHECK(s.learning.alpha.decay == 0.9999);
  CHECK(s.learning.epsilon.initial == 0.2);
  CHECK(s.learning.epsilon.decay == 0.99975);
  CHECK(s.learning.flow.n_min == 17.0);
  CHECK(s.learning.flow.source == FlowSource::exact);
  CHECK(s.learning.flow.learn_steps == 10'000'000);
  CHECK(s.learning.flow.gamma == 0.97);
  REQUIRE(s.learning.flow.alpha.has_value());
  CHECK(s.learning.flow.alpha->initial == 0.5);
  CHECK(s.learning.flow.alpha->decay == 1.0);
  CHECK(s.learning.flow.online_epsilon == 1e-3);
  CHECK(s.learning.cfq.pi_tf == cfq::scenario::PiTfRule::aimed);
  CHECK(s.learning.cfq.release == cfq::scenario::ReleaseRule::gate);
  CHECK(!s.learning.cfq.release_distance);
  CHECK(s.learning.cfq.flow_exit == cfq::scenario::FlowExit::release);
  CHECK(s.learning.cfq.entry_direction == cfq::scenario::EntryDirection::motion);
  CHECK(s.learning.cfq.entry_choice == cfq::scenario::EntryChoice::forward);
  CHECK(s.learning.alpha.over_run);
  CHECK(s.learning.epsilon.over_run);
  CHECK(s.macro_states.auto_split_goal);
  CHECK(s.learning.cfq.check_entry);
  CHECK_FALSE(s.learning.cfq.macro_timeout.has_value());  // auto
  CHECK(s.experiment.runs == 200);
  CHECK(s.experiment.episodes == 10'000);
  CHECK(s.experiment.block == 50);
  CHECK(s.experiment.max_steps == 20'000);
  CHECK(s.experiment.final_window == 500);
  CHECK(s.experiment.threads == 0);
  CHECK_FALSE(s.experiment.reference.optimal);
  CHECK_FALSE(s.experiment.reference.best_q.has_value());
  CHECK(s.output.dir == "results/tiny");
  CHECK(s.output.plots);
}

TEST_CASE("every key of the format is read", "[scenario][loader]") {
  cfq::test::TempDir dir;
  const auto file = dir.write("full.yaml", R"(name: full
seed: 42
world:
  bounds: [-1.0, -2.0, 9.0, 8.0]
  walls:
    - rect: [4.0, -2.0, 4.5, 3.0]
    - segment: [[-1.0, 5.0], [2.0, 5.0]]
      thickness: 0.2
    - polygon: [[6, 6], [7, 6], [7, 7]]
  ground:
    friction: 0.7
    patches:
      - name: oil
        rect: [0.0, 0.0, 2.0, 1.0]
        friction: 0.05
        cost_rate: 0.5
        slip: 0.3
      - name: cliff
        polygon: [[5, -2], [9, -2], [9, -1], [5, -1]]
        entry_cost: 100.0
        reset_to_start: true
      - name: puddle
        circle: {center: [1.0, 3.0], radius: 0.5}
goal:
  circle: {center: [-0.5, 7.5], radius: 0.4}
start:
  points: [[8.0, 7.0], [1.0, -1.0]]
robot: {radius: 0.2, mass: 3.0, speed: 0.5, direction_noise: 0.1}
physics:
  backend: grid
  dt: 0.01
  velocity_iterations: 6
  position_iterations: 2
  slip: 0.1
  gravity: 9.8
discretisation:
  lattice: square4
  cells: [50, 40]
  hold: fixed
  interval: 0.2
  max_interval: 2.0
macro_states:
  uniform: [5, 4]
reward: {time_cost: 2.0, collision_cost: 3.0, goal_reward: 10.0}
learning:
  algorithm: cfq-online
  gamma: 0.95
  time_unit: 0.25
  alpha: {initial: 0.5, decay: 0.999}
  epsilon: {initial: 0.1, decay: 0.9}
  flow: {n_min: 12, source: learn, learn_steps: 5000, gamma: 0.9, alpha: {initial: 0.2, decay: 0.99},
         online_epsilon: 0.01}
  cfq: {pi_tf: literal, check_entry: false, macro_timeout: 0}
experiment:
  runs: 3
  episodes: 100
  block: 10
  max_steps: 500
  final_window: 20
  threads: 2
  reference: {optimal: true, best_q: {episodes: 900, eval_episodes: 100}}
output: {dir: out/full, plots: false}
)");
  const Scenario s = load_one(file);
  CHECK(s.seed == 42);
  CHECK(s.world.bounds.xmin == -1.0);
  CHECK(s.world.bounds.ymax == 8.0);
  REQUIRE(s.world.walls.size() == 3);
  CHECK(s.world.occupied(Vec2(4.25, 0.0)));
  CHECK(s.world.occupied(Vec2(0.5, 5.09)));
  CHECK_FALSE(s.world.occupied(Vec2(0.5, 5.11)));
  CHECK(s.world.occupied(Vec2(6.9, 6.5)));
  CHECK_FALSE(s.world.occupied(Vec2(6.1, 6.5)));
  CHECK(s.world.ground.friction == 0.7);
  REQUIRE(s.world.ground.patches.size() == 3);
  const auto& oil = s.world.ground.patches[0];
  CHECK(oil.name == "oil");
  CHECK(oil.friction == 0.05);
  CHECK(oil.cost_rate == 0.5);
  CHECK(oil.slip == 0.3);
  CHECK(oil.region.contains(Vec2(1.0, 0.5)));
  const auto& cliff = s.world.ground.patches[1];
  CHECK(cliff.entry_cost == 100.0);
  CHECK(cliff.reset_to_start);
  CHECK(cliff.friction == 0.7);  // the floor's friction when the patch gives none
  CHECK_FALSE(cliff.slip.has_value());
  CHECK(s.world.ground.patches[2].region.contains(Vec2(1.0, 3.4)));
  CHECK(s.goal.contains(Vec2(-0.5, 7.8)));
  CHECK_FALSE(s.goal.contains(Vec2(-0.5, 7.95)));
  CHECK_FALSE(s.start.random_free);
  REQUIRE(s.start.points.size() == 2);
  CHECK(s.start.points[1] == Vec2(1.0, -1.0));
  CHECK(s.robot.radius == 0.2);
  CHECK(s.robot.mass == 3.0);
  CHECK(s.robot.speed == 0.5);
  CHECK(s.robot.direction_noise == 0.1);
  CHECK(s.physics.backend == "grid");
  CHECK(s.physics.dt == 0.01);
  CHECK(s.physics.velocity_iterations == 6);
  CHECK(s.physics.position_iterations == 2);
  CHECK(s.physics.slip == 0.1);
  CHECK(s.physics.gravity == 9.8);
  CHECK(s.discretisation.lattice == LatticeKind::square4);
  CHECK(s.discretisation.cols == 50);
  CHECK(s.discretisation.rows == 40);
  CHECK(s.discretisation.hold == Hold::fixed);
  CHECK(s.discretisation.interval == 0.2);
  CHECK(s.discretisation.max_interval == 2.0);
  CHECK(s.macro_states.blocks_x == 5);
  CHECK(s.macro_states.blocks_y == 4);
  CHECK(s.reward.time_cost == 2.0);
  CHECK(s.reward.collision_cost == 3.0);
  CHECK(s.reward.goal_reward == 10.0);
  CHECK(s.learning.algorithm == "cfq-online");
  CHECK(s.learning.gamma == 0.95);
  CHECK(s.learning.time_unit == 0.25);
  CHECK(s.learning.alpha.initial == 0.5);
  CHECK(s.learning.alpha.decay == 0.999);
  CHECK(s.learning.epsilon.initial == 0.1);
  CHECK(s.learning.epsilon.decay == 0.9);
  CHECK(s.learning.flow.n_min == 12.0);
  CHECK(s.learning.flow.source == FlowSource::learn);
  CHECK(s.learning.flow.learn_steps == 5000);
  CHECK(s.learning.flow.gamma == 0.9);
  REQUIRE(s.learning.flow.alpha.has_value());
  CHECK(s.learning.flow.alpha->initial == 0.2);
  CHECK(s.learning.flow.alpha->decay == 0.99);
  CHECK(s.learning.flow.online_epsilon == 0.01);
  CHECK(s.learning.cfq.pi_tf == cfq::scenario::PiTfRule::literal);
  CHECK_FALSE(s.learning.cfq.check_entry);
  CHECK(s.learning.cfq.macro_timeout == 0);
  CHECK(s.experiment.runs == 3);
  CHECK(s.experiment.episodes == 100);
  CHECK(s.experiment.block == 10);
  CHECK(s.experiment.max_steps == 500);
  CHECK(s.experiment.final_window == 20);
  CHECK(s.experiment.threads == 2);
  CHECK(s.experiment.reference.optimal);
  REQUIRE(s.experiment.reference.best_q.has_value());
  CHECK(s.experiment.reference.best_q->episodes == 900);
  CHECK(s.experiment.reference.best_q->eval_episodes == 100);
  CHECK(s.output.dir == "out/full");
  CHECK_FALSE(s.output.plots);
}

TEST_CASE("include deep-merges the file over its base, relative to the including file",
          "[scenario][loader]") {
  cfq::test::TempDir dir;
  dir.write("shared/base.yaml", R"(name: base
world: {bounds: [0, 0, 10, 10], ground: {friction: 0.5}}
goal: {rect: [0, 9, 1, 10]}
robot: {radius: 0.1, mass: 2.0}
)");
  const auto file = dir.write("task.yaml", R"(name: task
include: shared/base.yaml
robot: {mass: 7.0}
)");
  const Scenario s = load_one(file);
  CHECK(s.name == "task");
  CHECK(s.robot.radius == 0.1);  // from the base
  CHECK(s.robot.mass == 7.0);    // the including file wins
  CHECK(s.world.ground.friction == 0.5);
}

TEST_CASE("variants are merged over the rest of the file, and set overrides win over both",
          "[scenario][loader]") {
  cfq::test::TempDir dir;
  const auto file = dir.write("v.yaml", std::string(minimal) + R"(learning: {algorithm: cfq, gamma: 0.9}
variants:
  - {name: q-100, learning: {algorithm: q}}
  - {name: cfq-36, macro_states: {uniform: [5, 5]}}
)");
  const std::vector<Scenario> all = load_scenarios(file);
  REQUIRE(all.size() == 2);
  CHECK(all[0].variant == "q-100");
  CHECK(all[0].name == "tiny");
  CHECK(all[0].learning.algorithm == "q");
  CHECK(all[0].learning.gamma == 0.9);  // deep merge keeps the sibling key
  CHECK(all[1].variant == "cfq-36");
  CHECK(all[1].learning.algorithm == "cfq");
  CHECK(all[1].macro_states.blocks_x == 5);

  const std::vector<Scenario> set =
      load_scenarios(file, {"learning.algorithm=coarse-q", "seed=9", "macro_states.uniform=[2, 2]"});
  for (const Scenario& s : set) {
    CHECK(s.learning.algorithm == "coarse-q");
    CHECK(s.seed == 9);
    CHECK(s.macro_states.blocks_x == 2);
  }
}

TEST_CASE("set overrides are validated like the file's, with a located error", "[scenario][loader]") {
  cfq::test::TempDir dir;
  const auto file = dir.write("tiny.yaml", minimal);
  try {
    (void)load_scenarios(file, {"seed=3", "learning.gamma=2"});
    FAIL("no error");
  } catch (const ScenarioError& e) {
    CHECK(e.where().file == "--set[2]");
    CHECK(e.key_path() == "learning.gamma");
    CHECK_THAT(e.message(), Catch::Contains("(0, 1]"));
  }
  // An empty value is refused (it was read as null: every default of the key); null itself is still a value.
  for (const char* empty : {"robot=", "learning.cfq.planning= "}) {
    try {
      (void)load_scenarios(file, {empty});
      FAIL("no error for " << empty);
    } catch (const ScenarioError& e) {
      CHECK(e.where().file == "--set[1]");
      CHECK_THAT(e.message(), Catch::Contains("no value after '='"));
    }
  }
  CHECK_NOTHROW(load_scenarios(file, {"experiment.stuck_time=null"}));
  try {
    (void)load_scenarios(file, {"robot.radiuss=2"});
    FAIL("no error");
  } catch (const ScenarioError& e) {
    CHECK(e.key_path() == "robot.radiuss");
    CHECK_THAT(e.message(), Catch::Contains("did you mean 'radius'"));
  }
  CHECK_THROWS_AS(load_scenarios(file, {"novalue"}), ScenarioError);
  CHECK_THROWS_AS(load_scenarios(file, {"name.sub=3"}), ScenarioError);
}

// `experiment.runs: many` with --runs 1 used to run, though `cfq check FILE` refuses the file.
TEST_CASE("a bad value in the file is refused at its place even when an override replaces it",
          "[scenario][loader]") {
  cfq::test::TempDir dir;
  const auto file = dir.write("runs.yaml", std::string(minimal) + "experiment:\n  runs: many\n");
  try {
    (void)load_scenarios(file, {"experiment.runs=1"});
    FAIL("no error");
  } catch (const ScenarioError& e) {
    CHECK(e.where().file == file.string());
    CHECK(e.key_path() == "experiment.runs");
    CHECK_THAT(e.message(), Catch::Contains("expected an integer, got 'many'"));
  }
  // A good file takes the override as before.
  const auto good = dir.write("good.yaml", std::string(minimal) + "experiment:\n  runs: 3\n");
  CHECK(load_scenarios(good, {"experiment.runs=1"}).front().experiment.runs == 1);
}

TEST_CASE("an ascii map's first row is the top of the world", "[scenario][loader][ascii]") {
  cfq::test::TempDir dir;
  const auto file = dir.write("a.yaml", R"(name: ascii
world:
  ascii:
    cell: 1.0
    rows: |
      #####
      #G.o#
      #..S#
      #####
    legend: {'o': oil}
  ground:
    patches:
      - {name: oil, friction: 0.05}
discretisation: {cells: [5, 4]}
macro_states: {uniform: [1, 1]}
)");
  const Scenario s = load_one(file);
  CHECK(s.world.bounds.xmax == 5.0);
  CHECK(s.world.bounds.ymax == 4.0);
  // G is in the second text row from the top: y in [2, 3], x in [1, 2].
  CHECK(s.goal.contains(Vec2(1.5, 2.5)));
  CHECK_FALSE(s.goal.contains(Vec2(1.5, 1.5)));
  REQUIRE(s.start.points.size() == 1);
  CHECK(s.start.points[0] == Vec2(3.5, 1.5));
  CHECK(s.world.ground.patches[0].region.contains(Vec2(3.5, 2.5)));
  CHECK(s.world.occupied(Vec2(0.5, 0.5)));
  CHECK(s.world.occupied(Vec2(2.5, 3.5)));
  CHECK_FALSE(s.world.occupied(Vec2(2.5, 2.5)));
}

TEST_CASE("a ROS map: relative image, origin, row flip, negate and thresholds", "[scenario][loader][ros]") {
  cfq::test::TempDir dir;
  // 4 x 3 pixels. Top row: black, grey 100, grey 200, white. Rows below are white but for one black pixel at
  // the bottom right.
  dir.write("maps/img/room.pgm", "P2\n4 3\n255\n0 100 200 255\n255 255 255 255\n255 255 255 0\n");
  const std::string map_yaml = "image: img/room.pgm\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\n";
  dir.write("maps/room.yaml", map_yaml + "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  dir.write("maps/room_negated.yaml", map_yaml + "negate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  dir.write("maps/room_low.yaml", map_yaml + "negate: 0\noccupied_thresh: 0.2\nfree_thresh: 0.1\n");
  // The goal must hold a free cell of each map, so it moves with the free space.
  // Unknown pixels count as free here, as they did before world.unknown (its own test is below).
  const auto scenario_for = [&](const std::string& map, const std::string& goal = "[2.0, 2.0, 3.0, 3.0]") {
    return dir.write("s.yaml", "name: ros\nworld: {map: maps/" + map +
                                   ", unknown: free}\ngoal: {rect: " + goal +
                                   "}\ndiscretisation: {cells: [4, 3]}\nmacro_states: {uniform: [1, 1]}\n");
  };
  {
    const Scenario s = load_one(scenario_for("room.yaml"));
    const auto& r = *s.world.raster;
    CHECK(r.width == 4);
    CHECK(r.height == 3);
    CHECK(s.world.bounds.xmin == 1.0);
    CHECK(s.world.bounds.ymin == 2.0);
    CHECK(s.world.bounds.xmax == 3.0);
    CHECK(s.world.bounds.ymax == 3.5);
    // The image's top-left pixel is the world's top-left cell.
    CHECK(s.world.occupied(Vec2(1.25, 3.25)));
    // Grey 100: p = 1 - 100/255 = 0.61 <= 0.65, not occupied.
    CHECK_FALSE(s.world.occupied(Vec2(1.75, 3.25)));
    // The image's bottom-right pixel is the world's bottom-right cell.
    CHECK(s.world.occupied(Vec2(2.75, 2.25)));
    CHECK_FALSE(s.world.occupied(Vec2(1.25, 2.25)));
  }
  {
    const Scenario s = load_one(scenario_for("room_negated.yaml", "[1.5, 3.0, 2.0, 3.5]"));
    // With negate, white is occupied and black is free: p = shade.
    CHECK_FALSE(s.world.occupied(Vec2(1.25, 3.25)));
    CHECK(s.world.occupied(Vec2(2.75, 3.25)));
    CHECK(s.world.occupied(Vec2(1.25, 2.25)));
    // Grey 200: p = 0.78 > 0.65.
    CHECK(s.world.occupied(Vec2(2.25, 3.25)));
  }
  {
    const Scenario s = load_one(scenario_for("room_low.yaml"));
    // Grey 200: p = 1 - 200/255 = 0.216 > 0.2, occupied at the lower threshold.
    CHECK(s.world.occupied(Vec2(2.25, 3.25)));
  }
}

TEST_CASE("P5 maps read like P2 maps", "[scenario][loader][ros]") {
  cfq::test::TempDir dir;
  std::string p5 = "P5\n# a comment\n2 2\n255\n";
  p5 += std::string{'\x00', '\xff', '\xff', '\xff'};
  dir.write("m.pgm", p5);
  dir.write("m.yaml", "image: m.pgm\nresolution: 1.0\norigin: [0.0, 0.0, 0.0]\n");
  const auto file = dir.write("s.yaml",
                              "name: p5\nworld: {map: m.yaml}\ngoal: {rect: [1, 0, 2, 1]}\n"
                              "discretisation: {cells: [2, 2]}\nmacro_states: {uniform: [1, 1]}\n");
  const Scenario s = load_one(file);
  CHECK(s.world.occupied(Vec2(0.5, 1.5)));
  CHECK_FALSE(s.world.occupied(Vec2(0.5, 0.5)));
}

TEST_CASE("the shipped house loads with its four learners and their reference", "[scenario][loader]") {
  const std::vector<Scenario> all = load_scenarios(cfq::test::source_dir() / "scenarios/house.yaml");
  REQUIRE(all.size() == 5);
  CHECK(all[4].learning.algorithm == "planner-ground");
  CHECK(all[0].name == "house");
  CHECK(all[0].variant == "q-100x100");
  CHECK(all[2].learning.algorithm == "cfq");
  CHECK(all[0].seed == 7);
  CHECK(all[0].world.walls.size() > 10);
  CHECK(all[0].goal.contains(Vec2(0.5, 9.5)));
}

TEST_CASE("a sweep expands into one named variant per point, each validated", "[scenario][sweep]") {
  cfq::test::TempDir dir;
  const auto file = dir.write("s.yaml", R"(name: s
include: )" + (cfq::test::source_dir() / "scenarios/house/base.yaml").string() +
                                            R"(
physics: {backend: grid}
sweep:
  learning.flow.n_min: [5, 17]
  learning.alpha.initial: [0.1, 0.3]
  learning.epsilon.initial: [0.2]
  seeds: [1, 2]
)");
  const std::vector<Scenario> points = load_scenarios(file);
  REQUIRE(points.size() == 8);
  // The last key varies fastest; a label shared by two keys is the full path.
  CHECK(points[0].variant == "n_min=5,learning.alpha.initial=0.1,learning.epsilon.initial=0.2,seed=1");
  CHECK(points[1].variant == "n_min=5,learning.alpha.initial=0.1,learning.epsilon.initial=0.2,seed=2");
  CHECK(points[7].variant == "n_min=17,learning.alpha.initial=0.3,learning.epsilon.initial=0.2,seed=2");
  CHECK(points[7].learning.flow.n_min == 17.0);
  CHECK(points[7].learning.alpha.initial == 0.3);
  CHECK(points[7].seed == 2);
  REQUIRE(points[7].sweep.size() == 4);
  CHECK(points[7].sweep[0].key == "learning.flow.n_min");
  CHECK(points[7].sweep[0].value == "17");
}

TEST_CASE("a sweep's bad value is located at the sweep, with its key", "[scenario][sweep]") {
  cfq::test::TempDir dir;
  const std::string include =
      "include: " + (cfq::test::source_dir() / "scenarios/house/base.yaml").string() + "\n";
  const auto bad_value = dir.write("a.yaml", "name: a\n" + include + "sweep:\n  learning.gamma: [0.9, 7]\n");
  CHECK_THROWS_WITH(load_scenarios(bad_value),
                    Catch::EndsWith("a.yaml:4:25: learning.gamma: must be in (0, 1], got 7"));
  const auto not_list = dir.write("b.yaml", "name: b\n" + include + "sweep:\n  learning.gamma: 0.9\n");
  CHECK_THROWS_WITH(
      load_scenarios(not_list),
      Catch::EndsWith("b.yaml:4:19: sweep.learning.gamma: expected a non-empty list of values"));
  const auto unknown = dir.write("c.yaml", "name: c\n" + include + "sweep:\n  learning.gama: [0.9]\n");
  CHECK_THROWS_WITH(load_scenarios(unknown),
                    Catch::Contains("learning.gama: unknown key; did you mean 'gamma'?"));
}

TEST_CASE("a raster's set cells merge into disjoint rectangles that cover them exactly",
          "[scenario][walls]") {
  Raster raster;
  raster.resolution = 0.5;
  raster.width = 6;
  raster.height = 4;
  // From the bottom row: an L (a 2 x 3 block with a foot), a lone pixel, a checkerboard row.
  raster.occupied = {1, 1, 1, 0, 0, 1,  //
                     1, 1, 0, 0, 0, 0,  //
                     1, 1, 0, 1, 0, 0,  //
                     1, 0, 1, 0, 1, 0};
  const std::vector<Rect> rects = merged_rects(raster);
  // The L is two boxes (its foot and the block above), the lone pixels one each, the top row three.
  CHECK(rects.size() == 2 + 2 + 3);
  for (int row = 0; row < raster.height; ++row) {
    for (int col = 0; col < raster.width; ++col) {
      const Vec2 centre((col + 0.5) * 0.5, (row + 0.5) * 0.5);
      int covering = 0;
      for (const Rect& r : rects) covering += r.contains(centre) ? 1 : 0;
      INFO("col " << col << ", row " << row);
      CHECK(covering == raster.occupied[static_cast<std::size_t>(row * raster.width + col)]);
    }
  }
}

// A 4096 x 4096 map whose lower half was a one-pixel checkerboard took Box2D 3.3 GB, one box per pixel, and
// ended in SIGSEGV; its boxes are counted at the check now.
TEST_CASE("a speckled map that would make too many Box2D boxes is refused at world.map",
          "[scenario][walls]") {
  cfq::test::TempDir dir;
  const int width = 800, height = 700;  // 280,000 black pixels on a checkerboard
  std::string pixels(static_cast<std::size_t>(width) * height, '\xfe');
  for (int row = 0; row < height; ++row)
    for (int col = (row % 2); col < width; col += 2)
      pixels[static_cast<std::size_t>(row) * width + col] = '\0';
  dir.write("checker.pgm",
            "P5\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n" + pixels);
  dir.write("checker.yaml",
            "image: checker.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const auto file = dir.write("s.yaml",
                              "name: speckled\nworld: {map: checker.yaml, unknown: free}\n"
                              "goal: {rect: [0, 0, 40, 35]}\ndiscretisation: {cells: [80, 70]}\n"
                              "macro_states: {uniform: [1, 1]}\n");
  try {
    (void)load_scenarios(file);
    FAIL("no error");
  } catch (const ScenarioError& e) {
    CHECK(e.key_path() == "world.map");
    CHECK(e.where().line == 2);
    CHECK_THAT(e.message(), Catch::Contains("the walls make 280000 Box2D boxes") &&
                                Catch::Contains("above the limit of 250000"));
  }
}

TEST_CASE("limits across keys are checked with the overrides applied, not on the file alone",
          "[scenario][loader]") {
  cfq::test::TempDir dir;
  // A decision of 1 s at dt 1e-9 is refused on Box2D, and fine on the grid world the override asks for.
  const auto file = dir.write("dt.yaml", std::string(minimal) + "physics:\n  dt: 1e-9\n");
  CHECK_THROWS_WITH(load_scenarios(file), Catch::Contains("physics steps"));
  CHECK(load_one(file, {"physics.backend=grid"}).physics.backend == "grid");
}

TEST_CASE(
    "a robot preset over an included robot replaces its figures, and the file's own keys beside it stay",
    "[scenario][preset]") {
  cfq::test::TempDir dir;
  const std::string include =
      "include: " + (cfq::test::source_dir() / "scenarios/house/base.yaml").string() + "\n";
  // The house's robot is a 0.15 m, 5 kg disc at 1 m/s: the preset's published figures replace all of them.
  const auto burger = dir.write("b.yaml", "name: b\n" + include + "robot: {preset: turtlebot3_burger}\n");
  const Scenario b = load_scenarios(burger).front();
  CHECK(b.robot.drive == cfq::scenario::Drive::differential);
  CHECK(b.robot.radius == 0.105);
  CHECK(b.robot.mass == 1.0);
  CHECK(b.robot.speed == 0.22);
  CHECK(b.robot.turn_rate == 2.84);
  CHECK(b.discretisation.headings == cfq::scenario::default_differential_headings);
  // A figure given beside the preset in the same mapping is the file's.
  const auto wider =
      dir.write("w.yaml", "name: w\n" + include + "robot: {preset: turtlebot3_burger, radius: 0.12}\n");
  CHECK(load_scenarios(wider).front().robot.radius == 0.12);
  // --set robot.preset over the house: the waffle's figures, not the house's.
  const Scenario w =
      load_scenarios(cfq::test::source_dir() / "scenarios/house.yaml", {"robot.preset=turtlebot3_waffle_pi"})
          .front();
  CHECK(w.robot.radius == 0.22);
  CHECK(w.robot.mass == 1.8);
  CHECK(w.robot.speed == 0.26);
  CHECK(w.robot.turn_rate == 1.82);
  // A preset is a differential drive: a holonomic one beside it is a contradiction.
  const auto both =
      dir.write("c.yaml", "name: c\n" + include + "robot: {preset: turtlebot3_burger, drive: holonomic}\n");
  CHECK_THROWS_WITH(load_scenarios(both), Catch::Contains("robot.drive: a preset is a differential drive"));
}
