#include "cfq/learning/learners.hpp"

#include <stdexcept>
#include <string>

#include "cfq/learning/cfq_learning.hpp"
#include "cfq/learning/coarse_q_learning.hpp"
#include "cfq/learning/external_learner.hpp"
#include "cfq/learning/ground_planner.hpp"
#include "cfq/learning/planner.hpp"
#include "cfq/learning/q_learning.hpp"

namespace cfq::learning {

const std::vector<Learner>& learners() {
  // Constant data, built once: the registration of every learner.
  static const std::vector<Learner> registered{
      q_learning_learner(), coarse_q_learner(),       cfq_learner(),     cfq_online_learner(),
      planner_learner(),    ground_planner_learner(), external_learner()};
  return registered;
}

const Learner& learner(std::string_view name) {
  for (const Learner& l : learners()) {
    if (l.name == name) return l;
  }
  std::string known;
  for (const std::string_view n : learner_names()) known += (known.empty() ? "" : " | ") + std::string(n);
  throw std::invalid_argument("learning.algorithm: unknown learner '" + std::string(name) + "' (one of " +
                              known + ")");
}

std::vector<std::string_view> learner_names() {
  std::vector<std::string_view> names;
  for (const Learner& l : learners()) names.push_back(l.name);
  return names;
}

}  // namespace cfq::learning
