#include "cfq/experiment/request.hpp"

#include <catch2/catch.hpp>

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
  const auto all = experiment::load_request({file, {"experiment.runs=7"}, {}, std::nullopt, std::nullopt});
  REQUIRE(all.size() == 2);
  CHECK(all[0].experiment.runs == 7);
  CHECK(all[1].experiment.episodes == 40);
  const auto chosen = experiment::load_request({file, {"experiment.runs=7"}, {"b"}, 2, 10});
  REQUIRE(chosen.size() == 1);
  CHECK(chosen[0].variant == "b");
  CHECK(chosen[0].learning.algorithm == "q");
  CHECK(chosen[0].experiment.runs == 2);  // --runs after --set
  CHECK(chosen[0].experiment.episodes == 10);
  CHECK(experiment::default_output(chosen) == "results/two");
  CHECK_THROWS_WITH(experiment::load_request({file, {}, {"c"}, std::nullopt, std::nullopt}),
                    Catch::EndsWith("two.yaml: no variant 'c' (there are: a, b)"));
}
