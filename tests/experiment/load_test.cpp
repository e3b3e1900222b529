// experiment/load, the front door: the checks that need the spaces, each at its place in the file, and the
// spaces they built kept for the runner.
#include "cfq/experiment/load.hpp"

#include <catch2/catch.hpp>

#include "support/temp_dir.hpp"

using namespace cfq;

namespace {

// A wall across the middle with a gap at the top: the lower-left corner is cut off behind a second wall.
const char* const rooms = R"(name: rooms
world:
  bounds: [0, 0, 6, 4]
  walls:
    - rect: [2.8, 0, 3.2, 3]
    - rect: [0, 1, 1, 1.2]
    - rect: [1, 0, 1.2, 1.2]
goal: {rect: [5, 3, 6, 4]}
start: {points: [[4, 1], [3, 1], [0.5, 0.5], [5.5, 3.5]]}
physics: {backend: grid}
discretisation: {cells: [30, 20]}
macro_states: {uniform: [2, 2]}
variants:
  - {name: a}
  - {name: b, learning: {algorithm: q}}
sweep: {experiment.episodes: [10, 20]}
)";

}  // namespace

TEST_CASE("each start point is refused at its place: in a wall, cut off from the goal, inside the goal",
          "[experiment][load]") {
  test::TempDir dir;
  const auto file = dir.write("rooms.yaml", rooms);
  // The first point is fine; the second is inside the middle wall (line 9, its item at column 28).
  CHECK_THROWS_WITH(experiment::load_scenarios(file),
                    Catch::EndsWith("rooms.yaml:9:26: start.points[1]: the start point is inside a wall"));
  CHECK_THROWS_WITH(experiment::load_scenarios(file, {"start.points=[[4, 1], [0.5, 0.5]]"}),
                    Catch::Contains("start.points[1]: the goal cannot be reached from this start point"));
  CHECK_THROWS_WITH(experiment::load_scenarios(file, {"start.points=[[5.5, 3.5]]"}),
                    Catch::Contains("start.points[0]: the start point is inside the goal"));
  CHECK_THROWS_WITH(experiment::load_scenarios(file, {"goal.rect=[2.9, 0.5, 3.1, 0.7]"}),
                    Catch::Contains("goal: the goal lies inside walls: it holds no free cell centre"));
  CHECK_THROWS_WITH(experiment::load_scenarios(file, {"start={random: free}", "goal.rect=[0, 0, 1, 1]"}),
                    Catch::Contains("start: no free cell outside the goal reaches the goal"));
}

TEST_CASE("the front door keeps the spaces it built, one per variant and sweep point, in order",
          "[experiment][load]") {
  test::TempDir dir;
  const auto file = dir.write("rooms.yaml", rooms);
  const std::vector<std::string> fine{"start.points=[[4, 1]]"};
  experiment::Spaces spaces;
  const auto variants = experiment::load_scenarios(file, fine, world::builtin_backends(), &spaces);
  REQUIRE(variants.size() == 4);  // a and b, each at two sweep points
  CHECK(spaces.size() == 4);
  for (const auto& v : variants) {
    const experiment::Space* space = spaces.find(v);
    REQUIRE(space != nullptr);
    CHECK(space->layout->scenario().variant == v.variant);
    CHECK(space->macro_states->count() == 4);
    // The cut-off corner is closed: 5 x 5 cells behind its walls, less the walls' own cells.
    CHECK_FALSE(space->layout->cut_off_cells().empty());
  }
  const std::vector<experiment::Space> ordered = experiment::load_spaces(file, fine);
  REQUIRE(ordered.size() == 4);
  for (std::size_t i = 0; i < ordered.size(); ++i) {
    CHECK(ordered[i].layout->scenario().variant == variants[i].variant);
    CHECK(ordered[i].layout->scenario().experiment.episodes == variants[i].experiment.episodes);
  }
  spaces.keep_only({variants[1]});
  CHECK(spaces.size() == 1);
  CHECK(spaces.find(variants[0]) == nullptr);
}
