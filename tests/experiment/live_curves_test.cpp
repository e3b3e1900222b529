#include "cfq/experiment/live_curves.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <iterator>

#include "support/temp_dir.hpp"

namespace cfq {
namespace {

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

experiment::BlockMeans block(long long end, double steps, double time) {
  experiment::BlockMeans b;
  b.end_episode = end;
  b.means.episodes = 10;
  b.means.steps = steps;
  b.means.time = time;
  return b;
}

}  // namespace

TEST_CASE("live curves: the runs on disk and the blocks done since, in curves.csv's lines",
          "[experiment][live_curves]") {
  test::TempDir dir;
  experiment::Plan plan;
  plan.result.variants.resize(2);
  plan.result.variants[0].scenario.variant = "cfq-16";
  plan.result.variants[0].backend_traits.continuous_time = true;
  plan.result.variants[0].runs.resize(2);
  plan.result.variants[0].runs[1].blocks = {block(10, 80.0, 8.0)};  // run 1 was on disk (--resume)
  plan.result.variants[1].scenario.variant = "q, on S";             // a name that needs quoting
  plan.result.variants[1].backend_traits.continuous_time = false;
  plan.result.variants[1].runs.resize(1);
  experiment::LiveCurves live(plan, dir.path(), std::chrono::hours(1));  // written only when asked
  CHECK_FALSE(live.latest());
  live.block(0, 0, block(10, 90.0, 9.5));
  live.block(1, 0, block(10, 500.0, 500.0));
  CHECK_FALSE(std::filesystem::exists(dir.path() / experiment::live_curves_file));  // not yet due
  const auto latest = live.latest();
  REQUIRE(latest);
  CHECK(latest->variant == "q, on S");
  CHECK(latest->end_episode == 10);
  CHECK(latest->mean == 500.0);
  CHECK_FALSE(latest->timed);  // the grid world counts steps
  live.write();
  const std::string expected = experiment::curves_header() +
                               experiment::curves_line("cfq-16", 0, block(10, 90.0, 9.5)) +
                               experiment::curves_line("cfq-16", 1, block(10, 80.0, 8.0)) +
                               experiment::curves_line("q, on S", 0, block(10, 500.0, 500.0));
  CHECK(read(dir.path() / experiment::live_curves_file) == expected);
  CHECK_THAT(expected, Catch::StartsWith("variant,run,block_end_episode,mean_steps,mean_time_s,"));
  CHECK_THAT(expected, Catch::Contains("\n\"q, on S\",0,10,500,500,"));
}

}  // namespace cfq
