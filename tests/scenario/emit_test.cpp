#include <catch2/catch.hpp>

#include <filesystem>

#include "cfq/experiment/load.hpp"
#include "cfq/scenario/document.hpp"
#include "cfq/scenario/emit.hpp"
#include "cfq/scenario/loader.hpp"
#include "support/shipped_scenarios.hpp"
#include "support/temp_dir.hpp"

using namespace cfq::scenario;
using cfq::experiment::load_scenarios;

TEST_CASE("the effective scenario reads back as the same scenario", "[scenario][emit]") {
  cfq::test::TempDir dir;
  const std::vector<Scenario> original =
      load_scenarios(cfq::test::source_dir() / "scenarios/house/base.yaml",
                     {"world.ground.patches=[{name: oil, rect: [1, 1, 2, 2], "
                      "friction: 0.05, slip: 0.2}]",
                      "learning.cfq.macro_timeout=40"});
  const std::string text = to_yaml(original);
  const std::vector<Scenario> again = load_scenarios(dir.write("config.yaml", text));
  REQUIRE(again.size() == 1);
  CHECK(to_yaml(again) == text);  // a fixed point
  const Scenario& s = again.front();
  CHECK(s.world.walls.size() == original.front().world.walls.size());
  CHECK(s.world.ground.patches.front().slip == 0.2);
  CHECK(s.learning.cfq.macro_timeout == 40);
  CHECK(s.physics.dt == original.front().physics.dt);  // 17 digits: the same double
}

TEST_CASE("variants, ascii maps and start points survive the round trip", "[scenario][emit]") {
  cfq::test::TempDir dir;
  const auto file = dir.write("a.yaml", R"(name: ascii
world:
  ascii:
    cell: 0.5
    rows: |
      ######
      #G...#
      #..S.#
      ######
physics: {backend: grid}
discretisation: {cells: [6, 4]}
macro_states: {uniform: [1, 1]}
variants:
  - {name: one, learning: {algorithm: q}}
  - {name: two, learning: {algorithm: coarse-q, epsilon: {initial: 0.5}}}
)");
  const std::vector<Scenario> original = load_scenarios(file);
  const std::string text = to_yaml(original);
  const std::vector<Scenario> again = load_scenarios(dir.write("config.yaml", text));
  REQUIRE(again.size() == 2);
  CHECK(to_yaml(again) == text);
  CHECK(again[0].variant == "one");
  CHECK(again[1].learning.algorithm == "coarse-q");
  CHECK(again[1].learning.epsilon.initial == 0.5);
  CHECK(again[0].start.points == original[0].start.points);
  CHECK(again[0].world.raster->occupied == original[0].world.raster->occupied);
  CHECK(again[0].goal.contains(Vec2(0.75, 1.25)));
}

TEST_CASE("every shipped scenario's config.yaml reads back as itself", "[scenario][emit]") {
  cfq::test::TempDir dir;
  int checked = 0;
  for (const std::filesystem::path& file : cfq::test::shipped_scenarios()) {
    INFO(file);
    const std::string text = to_yaml(load_scenarios(file));
    CHECK(to_yaml(load_scenarios(dir.write("config.yaml", text))) == text);
    ++checked;
  }
  CHECK(checked >= 15);
}
