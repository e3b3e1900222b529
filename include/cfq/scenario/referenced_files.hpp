// What a scenario takes from other files, as content rather than paths: the map's and keepout's pixels, the
// patch masks', the label image's levels and the flow file's bytes. The resume fingerprint and the Best-Q key
// include it, so that a map edited in place makes the records made on the old map foreign (config.yaml
// names only the paths).
#pragma once

#include <string>

#include "cfq/scenario/config.hpp"

namespace cfq::scenario {

// One line per referenced file, "KIND PATH DIGEST", in a fixed order; empty when the scenario references
// none. Reads the flow file in chunks (its size is bounded by the lattice, not by memory).
[[nodiscard]] std::string referenced_content(const Scenario& scenario);

}  // namespace cfq::scenario
