#include "cfq/experiment/request.hpp"

#include <catch2/catch.hpp>

#include "cfq/experiment/plan.hpp"
#include "support/temp_dir.hpp"

using namespace cfq;

namespace {

const char* const two = R"(name: two
world: {bounds: [0, 0, 5, 5]}
goal: {rect: [0, 4, 1, 5]}
discretisation: {cells: [10, 10]}
macro_states: {uniform: [1, 1]}
experiment: {runs: 3, episodes: 40}
output: {dir: results/two}
variants:
  - {name: a}
  - {name: b, learning: {algorithm: q}}
)";

}  // namespace

TEST_CASE("a request's runs and episodes win over its overrides, its variants choose by name",
          "[experiment][request]") {
  test::TempDir dir;
  const auto file = dir.write("two.yaml", two);
  const auto all =
      experiment::load_request({file, {"experiment.runs=7"}, {}, std::nullopt, std::nullopt}).variants;
  REQUIRE(all.size() == 2);
  CHECK(all[0].experiment.runs == 7);
  CHECK(all[1].experiment.episodes == 40);
  const auto chosen = experiment::load_request({file, {"experiment.runs=7"}, {"b"}, 2, 10}).variants;
  REQUIRE(chosen.size() == 1);
  CHECK(chosen[0].variant == "b");
  CHECK(chosen[0].learning.algorithm == "q");
  CHECK(chosen[0].experiment.runs == 2);  // --runs after --set
  CHECK(chosen[0].experiment.episodes == 10);
  CHECK(experiment::default_output(chosen) == "results/two");
  CHECK_THROWS_WITH(experiment::load_request({file, {}, {"c"}, std::nullopt, std::nullopt}),
                    Catch::EndsWith("two.yaml: no variant 'c' (there are: a, b)"));
}

TEST_CASE(
    "the spaces the front door built for its checks are the runner's: built once, for the variants chosen",
    "[experiment][request]") {
  test::TempDir dir;
  const auto file = dir.write("two.yaml", two);
  const experiment::LoadedRequest loaded = experiment::load_request({file, {}, {"b"}, 1, 5});
  REQUIRE(loaded.variants.size() == 1);
  REQUIRE(loaded.spaces->size() == 1);  // variant a's space was built for its checks and dropped
  const experiment::Space* space = loaded.spaces->find(loaded.variants[0]);
  REQUIRE(space != nullptr);
  CHECK(space->layout->free_space().free_count() == 100);
  CHECK(space->macro_states->count() == 1);

  experiment::RunnerOptions options;
  options.out = dir.path() / "out";
  options.threads = 1;
  options.spaces = loaded.spaces;
  const experiment::Plan plan = experiment::plan_experiment(loaded.variants, options);
  REQUIRE(plan.spaces.size() == 1);
  CHECK(plan.spaces[0].layout == space->layout);  // the same objects, not copies
  CHECK(plan.spaces[0].macro_states == space->macro_states);

  // A scenario changed after loading is not given the space of the one it was: the runner builds its own.
  std::vector<scenario::Scenario> changed = loaded.variants;
  changed[0].discretisation.cols = 5;
  CHECK(loaded.spaces->find(changed[0]) == nullptr);
  options.out = dir.path() / "out-changed";  // the first plan still holds its folder
  const experiment::Plan own = experiment::plan_experiment(changed, options);
  CHECK(own.spaces[0].layout != space->layout);
  CHECK(own.spaces[0].layout->lattice().cols() == 5);
}
