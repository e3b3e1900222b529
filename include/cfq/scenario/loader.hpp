// Scenario loading: YAML in, validated config structs out (docs/scenario-format.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cfq/scenario/config.hpp"
#include "cfq/scenario/document.hpp"

namespace cfq::scenario {

// Loads a scenario file and returns one validated Scenario per variant (or the scenario itself when it has
// none). Resolves `include:`, deep-merges each variant over the rest of the file, then applies the
// `KEY.PATH=VALUE` overrides (so that they win over variants), then validates. Throws ScenarioError on any
// problem.
[[nodiscard]] std::vector<Scenario> load_scenarios(const std::filesystem::path& file,
                                                   const std::vector<std::string>& overrides = {});

// The merged documents of every variant, before validation: what load_scenarios validates.
[[nodiscard]] std::vector<Node> variant_documents(const std::filesystem::path& file,
                                                  const std::vector<std::string>& overrides = {});

// Validates one merged document.
[[nodiscard]] Scenario parse_scenario(const Node& document);

}  // namespace cfq::scenario
