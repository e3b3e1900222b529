// A scenario file's variants as documents: `include:` resolved, each variant merged over the rest of the
// file, the overrides applied, the sweep expanded into named points. scenario::parse_scenario reads each.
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

}  // namespace cfq::scenario
