#include "cfq/experiment/recording_environment.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "cfq/experiment/spaces.hpp"
#include "cfq/learning/make_agent.hpp"
#include "cfq/world/grid_world.hpp"
#include "support/layouts.hpp"
#include "support/temp_dir.hpp"

using namespace cfq;

namespace {

// A 9 x 9 grid, the goal the top-left cell, the start one cell east of it.
const char* const open_grid = R"(name: g
world: {bounds: [0, 0, 9, 9]}
goal: {rect: [0, 8, 1, 9]}
start: {points: [[1.5, 8.5]]}
physics: {backend: grid}
discretisation: {lattice: square8, cells: [9, 9]}
macro_states: {uniform: [1, 1]}
)";

std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream fields_in(line);
    std::string field;
    while (std::getline(fields_in, field, ',')) fields.push_back(field);
    rows.push_back(fields);
  }
  return rows;
}

}  // namespace

TEST_CASE("a trace ends each episode with where it ended, and says which reached the goal",
          "[experiment][trace]") {
  const auto layout = test::layout_from(open_grid);
  experiment::RecordingEnvironment recording(std::make_unique<world::GridWorld>(layout, 3));
  // Episode 0: west into the goal at once. Episode 1: north into the border, then east until the cap of 3
  // decisions.
  (void)recording.reset(1);
  REQUIRE(recording.step(4).terminated);
  (void)recording.reset(2);
  (void)recording.step(2);
  for (int i = 0; i < 2; ++i) (void)recording.step(0);
  test::TempDir dir;
  const auto file = dir.path() / "trace.csv";
  recording.write_csv(file, *experiment::build_macro_states(*layout));
  const auto rows = csv_rows(file);
  REQUIRE(rows.size() == 1 + 2 + 4);  // the header, a decision and its end, three decisions and their end
  const auto column = [&rows](const std::string& name) {
    const auto it = std::find(rows[0].begin(), rows[0].end(), name);
    REQUIRE(it != rows[0].end());
    return static_cast<std::size_t>(it - rows[0].begin());
  };
  const std::size_t terminated = column("terminated");
  const std::size_t action = column("action");
  CHECK(rows[1][action] == "4");
  CHECK(rows[1][terminated] == "1");  // the decision that reached the goal
  CHECK(rows[2][action] == "-1");     // the end row: at the goal
  CHECK(rows[2][column("mode")] == "end");
  CHECK(rows[2][column("x")] == "0.5");
  CHECK(rows[2][column("y")] == "8.5");
  CHECK(rows[2][terminated] == "1");
  for (int r = 3; r < 6; ++r) CHECK(rows[r][terminated] == "0");
  // The move north from the top row is blocked: one contact, held the whole step (the grid world's unit).
  CHECK(rows[3][column("collided")] == "1");
  CHECK(rows[3][column("contacts")] == "1");
  CHECK(rows[3][column("contact_time")] == "1");
  CHECK(rows[4][column("contacts")] == "0");
  CHECK(rows[3][column("clearance")] == "nan");  // the grid world knows no distance to a wall
  CHECK(rows[6][0] == "1");
  CHECK(rows[6][action] == "-1");
  CHECK(rows[6][column("x")] == "3.5");  // two cells east of the start, at the cap
  CHECK(rows[6][terminated] == "0");
}
