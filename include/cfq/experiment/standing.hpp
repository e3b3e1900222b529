// Who won and by how much: the standing of an experiment's variants, as the table of `cfq run`, summary.json
// and the report give it (docs/results.md, "against" and the winner).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "cfq/experiment/runner.hpp"

namespace cfq::experiment {

// A variant's result over a reference: its final steps over the exact optimum (or Best-Q's), or, where there
// is none, its time to the goal (steps on the grid world) over the fastest planner's among the variants. None
// for a planner, or where there is no reference.
struct Against {
  double ratio = 0.0;
  std::string reference;  // "optimum", "Best-Q", or the planner variant's name
};
[[nodiscard]] std::optional<Against> against(const ExperimentResult& result, std::size_t variant);

// The winner: of the learners (the variants that do not plan; of every variant where all plan), the highest
// share of final episodes that reached the goal with no contact, shares equal to 0.1 % (as printed) ranked
// by the lower mean time to the goal, or steps where time is the step count. None with fewer than two
// variants.
[[nodiscard]] std::optional<std::size_t> winner(const ExperimentResult& result);

// The rule above in one sentence for the result's backends (time where it is continuous, else steps), for
// summary.json, cfq run's table and the report.
[[nodiscard]] std::string winner_rule(const ExperimentResult& result);

}  // namespace cfq::experiment
