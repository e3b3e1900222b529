// Every malformed scenario under tests/data/bad/ fails with its one-line located error.
#include <catch2/catch.hpp>

#include <filesystem>
#include <iterator>
#include <set>
#include <string>

#include "cfq/experiment/load.hpp"
#include "cfq/scenario/error.hpp"
#include "cfq/scenario/loader.hpp"
#include "support/temp_dir.hpp"

namespace {

struct Expected {
  const char* file;        // below tests/data/bad/
  const char* error_file;  // the file the error points into (below tests/data/bad/), when not `file`
  int line;
  int column;
  const char* key_path;
  const char* message;  // a part of the message
};

const Expected corpus[] = {
    {"malformed_yaml.yaml", nullptr, 4, 5, "", "malformed YAML"},
    {"unknown_top_key.yaml", nullptr, 4, 1, "discretisaton", "did you mean 'discretisation'?"},
    {"unknown_nested_key.yaml", nullptr, 6, 3, "robot.mas", "did you mean 'mass'?"},
    {"missing_name.yaml", nullptr, 1, 1, "name", "required key is missing"},
    {"missing_world.yaml", nullptr, 1, 1, "world", "required key is missing"},
    {"radius_not_number.yaml", nullptr, 4, 17, "robot.radius", "expected a number, got 'big'"},
    {"radius_negative.yaml", nullptr, 5, 11, "robot.radius", "must be in [0.001, 10]"},
    {"mass_negative.yaml", nullptr, 5, 9, "robot.mass", "must be in [0.001, 1e+06]"},
    {"friction_negative.yaml", nullptr, 5, 15, "world.ground.friction", "must be >= 0"},
    {"gamma_zero.yaml", nullptr, 5, 10, "learning.gamma", "must be in (0, 1]"},
    {"gamma_above_one.yaml", nullptr, 4, 19, "learning.gamma", "must be in (0, 1]"},
    {"decay_zero.yaml", nullptr, 5, 32, "learning.alpha.decay", "must be in (0, 1]"},
    {"slip_above_one.yaml", nullptr, 6, 9, "physics.slip", "must be in [0, 1]"},
    {"headings_zero.yaml", nullptr, 5, 45, "discretisation.headings", "must be in [1, 16], got 0"},
    {"headings_above_16.yaml", nullptr, 5, 45, "discretisation.headings", "must be in [1, 16], got 17"},
    {"headings_on_grid.yaml", nullptr, 7, 13, "discretisation.headings", "needs physics.backend: box2d"},
    {"zero_cells.yaml", nullptr, 5, 11, "discretisation.cells[0]", "must be in [1, 10000]"},
    {"cells_not_integer.yaml", nullptr, 4, 26, "discretisation.cells[0]", "expected an integer"},
    {"macro_auto_target_zero.yaml", nullptr, 6, 18, "macro_states.auto.target", "must be in [1, 1e+06]"},
    {"macro_auto_target_above_free.yaml", nullptr, 6, 18, "macro_states.auto.target",
     "must not exceed the 16 free cells that reach the goal, got 17"},
    {"map_mode_unknown.yaml", "support/map_mode_unknown.yaml", 4, 7, "mode",
     "expected one of trinary | scale | raw"},
    {"map_image_not_an_image.yaml", "support/map_not_an_image.yaml", 1, 8, "image",
     "is neither a PGM (P2, P5) nor a PNG"},
    {"mask_unreadable.yaml", nullptr, 7, 21, "world.ground.patches[0].mask.map", "cannot read map file"},
    {"flow_other_lattice.yaml", nullptr, 7, 30, "learning.flow.file",
     "is for a square8 2 2 8 lattice, the scenario has square8 4 4 8"},
    {"flow_relabelled_v1.yaml", nullptr, 9, 30, "learning.flow.file", "more fields than version 1"},
    {"flow_extra_line.yaml", nullptr, 9, 30, "learning.flow.file", "holds more values than the lattice's"},
    {"flow_other_map.yaml", nullptr, 12, 30, "learning.flow.file",
     "is for another map: the same lattice, other walls (map deddcdeb4df58075, the scenario's "
     "3a62c85e00527bc6)"},
    {"mask_values_range.yaml", nullptr, 7, 57, "world.ground.patches[0].mask.values[1]",
     "must be in [-1, 100], got 160"},
    {"goal_in_unknown.yaml", nullptr, 4, 7, "goal", "lies in unknown space of the map"},
    {"macro_exceeding.yaml", nullptr, 6, 12, "macro_states.uniform", "exceed the lattice"},
    {"macro_rects_overlap.yaml", nullptr, 7, 5, "macro_states.rects", "covered twice"},
    {"macro_rects_uncovered.yaml", nullptr, 7, 5, "macro_states.rects", "covered by no rect"},
    {"goal_outside_bounds.yaml", nullptr, 4, 3, "goal", "outside the world bounds"},
    {"goal_in_wall.yaml", nullptr, 7, 3, "goal", "inside walls"},
    {"start_in_wall.yaml", nullptr, 10, 7, "start.points[1]", "inside a wall"},
    {"start_outside_bounds.yaml", nullptr, 5, 12, "start.points[0]", "outside the world bounds"},
    {"goal_unreachable.yaml", nullptr, 11, 12, "start.points[0]", "cannot be reached"},
    {"ascii_unequal_rows.yaml", nullptr, 8, 11, "world.ascii.rows[2]", "row has 4 characters"},
    {"ascii_unknown_char.yaml", nullptr, 8, 11, "world.ascii.rows[2]", "'x' is not in the legend"},
    {"map_missing.yaml", nullptr, 3, 8, "world.map", "cannot read map file"},
    {"map_is_the_image.yaml", nullptr, 3, 8, "world.map",
     "'support/tiny.pgm' is a PGM image: give the map's YAML descriptor (ROS map_server's: image, "
     "resolution, "
     "origin), as 'support/tiny.yaml' beside it would be"},
    {"map_name_too_long.yaml", nullptr, 3, 14, "world.map", "File name too long (ENAMETOOLONG)"},
    {"variant_include_name_too_long.yaml", nullptr, 6, 24, "variants[0].include",
     "File name too long (ENAMETOOLONG)"},
    {"map_image_missing.yaml", "support/map_without_image.yaml", 1, 8, "image", "cannot read"},
    {"map_bad_threshold.yaml", "support/map_bad_threshold.yaml", 4, 18, "occupied_thresh",
     "must be in [0, 1]"},
    {"include_cycle.yaml", "support/cycle_b.yaml", 1, 10, "include", "include cycle"},
    {"backend_unknown.yaml", nullptr, 4, 20, "physics.backend", "expected one of box2d | grid"},
    {"bounds_inverted.yaml", nullptr, 3, 11, "world.bounds", "xmax > xmin"},
    {"variant_duplicate.yaml", nullptr, 6, 12, "variants[1].name", "duplicate variant name 'a'"},
    // "a b" and "a_b" would share runs/a_b and tables/a_b (issue 32's fourth probe).
    {"variant_same_file_name.yaml", nullptr, 6, 12, "variants[1].name",
     "has the file name 'a_b' of variant 'a b'"},
    {"variant_bad_value.yaml", nullptr, 7, 27, "learning.algorithm", "got 'sarsa'"},
    {"patch_slip_range.yaml", nullptr, 8, 15, "world.ground.patches[0].slip", "must be in [0, 1]"},
    {"patch_without_region.yaml", nullptr, 6, 9, "world.ground.patches[0]", "has no rect"},
    {"epsilon_above_one.yaml", nullptr, 5, 22, "learning.epsilon.initial", "must be in [0, 1]"},
    {"duplicate_key.yaml", nullptr, 4, 22, "robot.radius", "duplicate key"},
    {"not_a_map.yaml", nullptr, 1, 1, "", "must be a YAML map"},
    {"name_not_utf8.yaml", nullptr, 1, 7, "name", "is not valid UTF-8 (byte 1)"},
    {"name_too_long.yaml", nullptr, 1, 7, "name", "has 251 bytes, above the limit of 128"},
    {"value_with_newline.yaml", nullptr, 4, 17, "robot.radius", "expected a number, got 'x"},
    // Line breaks to Unicode readers (U+2028 LINE SEPARATOR, U+0085 NEXT LINE) are escaped like \n.
    {"value_with_line_separator.yaml", nullptr, 5, 11, "robot.radius", "expected a number, got 'x"},
    {"variant_includes_itself.yaml", nullptr, 5, 24, "variants[0].include", "include cycle"},
    {"include_directory.yaml", nullptr, 2, 10, "include", "not a regular file"},
    {"alias_recursive.yaml", nullptr, 4, 11, "learning[0][0][0][0][0][0][0][0][0][0]...",
     "nests deeper than 64 levels"},
    {"world_narrower_than_robot.yaml", nullptr, 2, 16, "start.points[0]", "no room for the robot's disc"},
    {"ascii_cell_denormal.yaml", nullptr, 2, 23, "world.ascii.cell",
     "must be in [0.0001, 10000], got 5e-324"},
    {"alias_bomb.yaml", nullptr, 4, 20, "f[0][6][8][8][7][6]", "expands to more than 200000 nodes"},
    {"wall_segment_too_thin.yaml", nullptr, 5, 17, "world.walls[0].segment", "edge 1 is shorter than 0.01 m"},
    {"wall_rect_too_thin.yaml", nullptr, 5, 13, "world.walls[0].rect", "edge 0 is shorter than 0.01 m"},
    {"wall_sliver_polygon.yaml", nullptr, 5, 16, "world.walls[0].polygon", "thinner than 0.01 m"},
    // Found by the fuzzer: free_thresh left at its default above the map's occupied_thresh.
    {"map_default_free_above_occupied.yaml", "support/map_default_free_above_occupied.yaml", 4, 18,
     "occupied_thresh", "free_thresh must not exceed occupied_thresh"},
    {"radius_tiny.yaml", nullptr, 4, 17, "robot.radius", "must be in [0.001, 10], got 1e-200"},
    // A third probe (issue 22): inputs that passed the check and then aborted Box2D or ran out of memory.
    {"wall_coordinate_huge.yaml", nullptr, 5, 23, "world.walls[0].rect[3]",
     "must be in [-100000, 100000], got 3.5e38"},
    {"dt_tiny.yaml", nullptr, 5, 7, "physics.dt", "is 1e+09 physics steps"},
    {"max_interval_huge.yaml", nullptr, 5, 17, "discretisation.max_interval",
     "above the limit of 10000: lower it or raise physics.dt"},
    {"time_cost_huge.yaml", nullptr, 5, 14, "reward.time_cost", "must be in [0, 1e+12], got 1e308"},
    {"blocks_too_many.yaml", nullptr, 5, 46, "experiment.block", "blocks a run, above the limit of 1000000"},
};

}  // namespace

TEST_CASE("every malformed scenario reports its file, line, column and key path", "[scenario][bad]") {
  const std::filesystem::path dir = cfq::test::source_dir() / "tests/data/bad";
  for (const Expected& e : corpus) {
    INFO(e.file);
    const std::filesystem::path file = dir / e.file;
    REQUIRE(std::filesystem::exists(file));
    try {
      (void)cfq::experiment::load_scenarios(file);
      FAIL("no error for " << e.file);
    } catch (const cfq::scenario::ScenarioError& error) {
      INFO(error.what());
      const std::filesystem::path where = dir / (e.error_file != nullptr ? e.error_file : e.file);
      CHECK(std::filesystem::weakly_canonical(error.where().file) ==
            std::filesystem::weakly_canonical(where));
      CHECK(error.where().line == e.line);
      CHECK(error.where().column == e.column);
      CHECK(error.key_path() == e.key_path);
      CHECK_THAT(error.message(), Catch::Contains(e.message));
      // One line: the tool prints what() as it is, to terminals and to Unicode readers alike.
      const std::string what = error.what();
      CHECK(what.find('\n') == std::string::npos);
      CHECK(what.find("\xe2\x80\xa8") == std::string::npos);
      CHECK(what.find("\xc2\x85") == std::string::npos);
    }
  }
}

TEST_CASE("line breaks to Unicode readers are escaped in the printed line", "[scenario][bad]") {
  const auto file = cfq::test::source_dir() / "tests/data/bad/value_with_line_separator.yaml";
  try {
    (void)cfq::experiment::load_scenarios(file);
    FAIL("no error");
  } catch (const cfq::scenario::ScenarioError& error) {
    CHECK_THAT(std::string(error.what()), Catch::EndsWith("got 'x\\u2028y\\u0085z'"));
    CHECK(error.message() ==
          "expected a number, got 'x\xe2\x80\xa8y\xc2\x85z'");  // the raw text kept for callers
  }
}

TEST_CASE("the corpus lists every file under tests/data/bad", "[scenario][bad]") {
  std::set<std::string> listed;
  for (const Expected& e : corpus) listed.insert(e.file);
  std::set<std::string> present;
  for (const auto& entry : std::filesystem::directory_iterator(cfq::test::source_dir() / "tests/data/bad")) {
    if (entry.path().extension() == ".yaml") present.insert(entry.path().filename().string());
  }
  CHECK(listed == present);
  CHECK(listed.size() >= 25);
}

TEST_CASE("no input crashes the loader: truncations of a valid scenario fail cleanly or load",
          "[scenario][bad]") {
  // Every prefix of the shipped house file is either a valid scenario or a ScenarioError; nothing else
  // escapes.
  cfq::test::TempDir dir;
  const std::filesystem::path base = cfq::test::source_dir() / "scenarios/house/base.yaml";
  std::ifstream in(base);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  int errors = 0;
  for (std::size_t cut = 0; cut < text.size(); cut += 37) {
    const auto file = dir.write("prefix.yaml", text.substr(0, cut));
    try {
      (void)cfq::experiment::load_scenarios(file);
    } catch (const cfq::scenario::ScenarioError&) {
      ++errors;
    }
  }
  CHECK(errors > 0);
}
