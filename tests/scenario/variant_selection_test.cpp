#include "cfq/scenario/variant_selection.hpp"

#include <catch2/catch.hpp>

#include "cfq/experiment/load.hpp"
#include "cfq/scenario/loader.hpp"
#include "support/temp_dir.hpp"

using cfq::experiment::load_scenarios;
using cfq::scenario::Scenario;
using cfq::scenario::select_variants;

namespace {

const char* const three = R"(name: tiny
world: {bounds: [0, 0, 10, 10]}
goal: {rect: [0, 9, 1, 10]}
variants:
  - {name: a}
  - {name: b, learning: {gamma: 0.9}}
  - {name: c}
)";

std::vector<std::string> names_of(const std::vector<Scenario>& variants) {
  std::vector<std::string> names;
  for (const Scenario& v : variants) names.push_back(v.variant);
  return names;
}

}  // namespace

TEST_CASE("select_variants keeps the named variants in the file's order", "[scenario][variants]") {
  cfq::test::TempDir dir;
  const auto file = dir.write("three.yaml", three);
  const std::vector<Scenario> all = load_scenarios(file);
  CHECK(names_of(select_variants(all, {}, file)) == std::vector<std::string>{"a", "b", "c"});
  const std::vector<Scenario> chosen = select_variants(all, {"c", "b"}, file);
  CHECK(names_of(chosen) == std::vector<std::string>{"b", "c"});
  CHECK(chosen.front().learning.gamma == 0.9);  // the variant itself, its own keys merged
  CHECK(names_of(select_variants(all, {"a", "a"}, file)) == std::vector<std::string>{"a"});
}

TEST_CASE("a variant's name chooses the points of its sweep", "[scenario][variants]") {
  cfq::test::TempDir dir;
  const auto file = dir.write("three.yaml", three);
  const std::vector<Scenario> points = load_scenarios(file, {"sweep={learning.gamma: [0.5, 0.6]}"});
  CHECK(names_of(select_variants(points, {"b"}, file)) ==
        std::vector<std::string>{"b,gamma=0.5", "b,gamma=0.6"});
  CHECK(names_of(select_variants(points, {"a,gamma=0.6"}, file)) == std::vector<std::string>{"a,gamma=0.6"});
  CHECK_THROWS(select_variants(points, {"a,gamma"}, file));
}

TEST_CASE("select_variants names the file and the known variants for an unknown name",
          "[scenario][variants]") {
  cfq::test::TempDir dir;
  const auto file = dir.write("three.yaml", three);
  CHECK_THROWS_WITH(select_variants(load_scenarios(file), {"a", "d"}, file),
                    file.string() + ": no variant 'd' (there are: a, b, c)");
}

TEST_CASE("overrides cannot set the variants, which are expanded before them", "[scenario][variants]") {
  cfq::test::TempDir dir;
  const auto file = dir.write("three.yaml", three);
  CHECK_THROWS_WITH(load_scenarios(file, {"learning.gamma=0.5", "variants=null"}),
                    Catch::StartsWith("--set[2]:1:1: variants: variants cannot be set with --set"));
  CHECK_THROWS_WITH(load_scenarios(file, {"variants.0.name=x"}),
                    Catch::StartsWith("--set[1]:1:1: variants:"));
  CHECK(load_scenarios(file, {"learning.gamma=0.5"}).size() == 3);
}
