// The registry of cfq's learners: learning.algorithm names one of them. Registration is one line per learner
// in learners.cpp; each learner's entry (name, traits, factory) lives in its own file.
#pragma once

#include <string_view>
#include <vector>

#include "cfq/learning/learner.hpp"

namespace cfq::learning {

// Every registered learner, in the order the docs list them.
[[nodiscard]] const std::vector<Learner>& learners();
// The learner of that name; std::invalid_argument naming the known ones when there is none.
[[nodiscard]] const Learner& learner(std::string_view name);
[[nodiscard]] std::vector<std::string_view> learner_names();

}  // namespace cfq::learning
