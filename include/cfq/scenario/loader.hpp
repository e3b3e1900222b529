// Scenario parsing: YAML in, range-checked config structs out (docs/scenario-format.md). The checks that need
// the lattice, the free space, reachability, the macro-states or the learner registry are a layer above:
// experiment::load_scenarios (experiment/load.hpp) is the front door that makes them all.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cfq/scenario/config.hpp"
#include "cfq/scenario/document.hpp"

namespace cfq::scenario {

// One variant's merged document, and its coordinates when it is a point of a sweep.
struct VariantDocument {
  Node document;
  std::vector<SweepCoordinate> sweep;
};

// The merged documents of every variant of a file: resolves `include:`, deep-merges each variant over the
// rest of the file, applies the `KEY.PATH=VALUE` overrides (so that they win over variants), then expands the
// sweep. Throws ScenarioError where the file or an override is malformed.
[[nodiscard]] std::vector<VariantDocument> variant_documents(const std::filesystem::path& file,
                                                             const std::vector<std::string>& overrides = {});

// Every key of one merged document read and range-checked, cross-key limits included. Throws ScenarioError.
[[nodiscard]] Scenario parse_scenario(const Node& document);

}  // namespace cfq::scenario
