// The effective scenario as YAML, every default filled, numbers to 17 significant digits: loading the text
// gives the same structs again (the runner writes it next to each result as config.yaml).
#pragma once

#include <string>
#include <vector>

#include "cfq/scenario/config.hpp"

namespace cfq::scenario {

// One scenario as a complete file of the format (no include, no variants).
[[nodiscard]] std::string to_yaml(const Scenario& scenario);

// Several variants: the first as the file's body, and every variant in full under `variants:`.
[[nodiscard]] std::string to_yaml(const std::vector<Scenario>& variants);

}  // namespace cfq::scenario
