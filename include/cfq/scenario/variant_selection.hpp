// Choosing variants of a scenario file by name: `cfq run --variant NAME`, `cfq simulate --variant`, and the
// Python module's `variant=`.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cfq/scenario/config.hpp"

namespace cfq::scenario {

// The variants named in `names`, in the file's order; all of them when `names` is empty. A variant's name
// also chooses the points of its sweep ("cfq-16" chooses "cfq-16,target=5" and "cfq-16,target=30"). A name
// that is not a variant of `file` throws std::invalid_argument naming the file and listing the known names.
[[nodiscard]] std::vector<Scenario> select_variants(std::vector<Scenario> variants,
                                                    const std::vector<std::string>& names,
                                                    const std::filesystem::path& file);

}  // namespace cfq::scenario
