// Scenario parsing: one merged document (scenario/variant_documents.hpp) in, range-checked config structs out
// (docs/scenario-format.md). The checks that need
// the lattice, the free space, reachability, the macro-states or the learner registry are a layer above:
// experiment::load_scenarios (experiment/load.hpp) is the front door that makes them all.
#pragma once

#include "cfq/scenario/config.hpp"
#include "cfq/scenario/document.hpp"

namespace cfq::scenario {

// Every key of one merged document read and range-checked, cross-key limits included. Throws ScenarioError.
[[nodiscard]] Scenario parse_scenario(const Node& document);

}  // namespace cfq::scenario
