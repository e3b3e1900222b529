#include "cfq/discretisation/partition_repair.hpp"

#include <string>

#include "cfq/discretisation/constraints.hpp"
#include "cfq/discretisation/macro_states.hpp"

namespace cfq::discretisation {

void check_partition_target(const FreeSpace& free_space, int target) {
  if (target < 1) throw PartitionError("auto.target must be at least 1");
  if (target > free_space.free_count()) {
    throw PartitionError("auto.target " + std::to_string(target) + " exceeds the " +
                         std::to_string(free_space.free_count()) + " free cells");
  }
}

std::vector<int> violating_macro_states(const Lattice& lattice, const FreeSpace& free_space,
                                        std::vector<int> table, std::vector<int>* not_convex) {
  const LevelReport report = check_macro_level(lattice, free_space, MacroStates(std::move(table)));
  std::vector<int> offending;
  for (const ConstraintCheck* check : {&report.c1, &report.c3}) {
    offending.insert(offending.end(), check->offending_states.begin(), check->offending_states.end());
  }
  std::sort(offending.begin(), offending.end());
  offending.erase(std::unique(offending.begin(), offending.end()), offending.end());
  if (not_convex != nullptr) *not_convex = report.c1.offending_states;
  return offending;
}

}  // namespace cfq::discretisation
