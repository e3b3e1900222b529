// learning.algorithm: python — a learner supplied at run time by the caller, today a Python class through
// cfq.run(agent=...) (docs/python.md). The scenario only names it; the runner asks RunnerOptions for the
// agent, and `cfq run` refuses such a variant up front.
#pragma once

#include "cfq/learning/learner.hpp"

namespace cfq::learning {

[[nodiscard]] Learner external_learner();

}  // namespace cfq::learning
