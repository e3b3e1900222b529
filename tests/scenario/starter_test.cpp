#include "cfq/scenario/starter.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "cfq/experiment/load.hpp"
#include "support/temp_dir.hpp"

using namespace cfq;

namespace {

// The Nav2 depot's map, the goal at the pixel (40, 40), the scenario to be written into `dir`.
scenario::StarterRequest depot_request(const test::TempDir& dir) {
  scenario::StarterRequest request;
  request.map = test::source_dir() / "scenarios/maps/depot/depot.yaml";
  request.goal_pixel = std::array<int, 2>{40, 40};
  request.out = dir.path() / "depot-start.yaml";
  return request;
}

}  // namespace

TEST_CASE("starter cells: the robot's radius in whole pixels, at least one, grown to fit the lattice limit",
          "[scenario][starter]") {
  CHECK(scenario::starter_cell_size(0.15, 0.05, 10.0, 10.0) == Approx(0.15));
  CHECK(scenario::starter_cell_size(0.105, 0.05, 10.0, 10.0) == Approx(0.10));  // 2.1 pixels: 2
  CHECK(scenario::starter_cell_size(0.01, 0.05, 10.0, 10.0) == Approx(0.05));   // never below a pixel
  // 1 km x 1 km at 0.15 m would be 44 million cells: grown a pixel at a time to 0.5 m, 4 million.
  CHECK(scenario::starter_cell_size(0.15, 0.05, 1000.0, 1000.0) == Approx(0.5));
}

TEST_CASE("starter: the depot from a pixel of its image, a scenario that loads with every constraint holding",
          "[scenario][starter]") {
  const test::TempDir dir;
  const scenario::StarterRequest request = depot_request(dir);
  const scenario::Starter starter = scenario::plan_starter(request);
  CHECK(starter.cols == 202);  // 30.2 m at 0.15 m
  CHECK(starter.rows == 103);  // 15.35 m
  // Pixel (40, 40) from the top of a 307-pixel image of 0.05 m at the origin: its centre.
  CHECK(starter.goal.x() == Approx(40.5 * 0.05));
  CHECK(starter.goal.y() == Approx((307 - 40.5) * 0.05));
  CHECK(starter.yaml.find("cells: [202, 103]") != std::string::npos);
  CHECK(starter.yaml.find("macro_states: {auto: {}}") != std::string::npos);
  const auto file = dir.write("depot-start.yaml", starter.yaml);
  const auto spaces = experiment::load_spaces(file);
  REQUIRE(spaces.size() == 4);  // CFQ and planner-ground, on Box2D and on the grid world
  CHECK(spaces.front().layout->goal_cells().size() > 0);
  CHECK(spaces.front().layout->start_cells().size() > 10000);
  CHECK(spaces[2].layout->scenario().physics.backend == "grid");
}

TEST_CASE("starter: a TurtleBot3 preset's CFQ steers with the turn rates and sectors measured fastest for it",
          "[scenario][starter]") {
  const test::TempDir dir;
  scenario::StarterRequest request = depot_request(dir);
  const auto variants_of = [&](scenario::RobotPreset preset) {
    request.preset = preset;
    const auto file = dir.write("depot-start.yaml", scenario::plan_starter(request).yaml);
    return experiment::load_spaces(file);
  };
  // The waffle pi (D7): sixteen sectors for every variant, seven turn rates for CFQ, three for the planner.
  const auto waffle = variants_of(scenario::RobotPreset::turtlebot3_waffle_pi);
  REQUIRE(waffle.size() == 4);
  for (const auto& space : waffle) CHECK(space.layout->scenario().discretisation.headings == 16);
  CHECK(waffle[0].layout->scenario().robot.commands.turn_rates ==
        std::vector<double>{-1.0, -0.5, -0.25, 0.0, 0.25, 0.5, 1.0});
  CHECK(waffle[2].layout->scenario().robot.commands.turn_rates.size() == 7);  // CFQ on the grid world too
  CHECK(waffle[1].layout->scenario().robot.commands.turn_rates == std::vector<double>{-1.0, 0.0, 1.0});
  // The burger (D6): the default eight sectors, five turn rates for CFQ.
  const auto burger = variants_of(scenario::RobotPreset::turtlebot3_burger);
  CHECK(burger[0].layout->scenario().discretisation.headings == 8);
  CHECK(burger[0].layout->scenario().robot.commands.turn_rates ==
        std::vector<double>{-1.0, -0.5, 0.0, 0.5, 1.0});
  CHECK(burger[1].layout->scenario().robot.commands.turn_rates.size() == 3);
  // A disc has no commands to choose.
  request.preset = scenario::RobotPreset::none;
  CHECK(scenario::plan_starter(request).yaml.find("turn_rates") == std::string::npos);
}

TEST_CASE("starter: no goal, a goal off the image or on an occupied pixel, refused with what to give",
          "[scenario][starter]") {
  scenario::StarterRequest request;
  request.map = test::source_dir() / "scenarios/maps/depot/depot.yaml";
  request.out = "x.yaml";
  CHECK_THROWS_WITH(scenario::plan_starter(request), Catch::Contains("--goal X,Y (m) or --goal-pixel U,V"));
  request.goal_pixel = std::array<int, 2>{604, 0};
  CHECK_THROWS_WITH(scenario::plan_starter(request), Catch::Contains("outside the map's image of 604 x 307"));
  request.goal_pixel.reset();
  request.goal = scenario::Vec2(-50.0, -50.0);
  CHECK_THROWS_WITH(scenario::plan_starter(request), Catch::Contains("lies on unknown space"));
}
