#include "cfq/learning/macro_model.hpp"

#include <algorithm>
#include <cmath>

namespace cfq::learning {

MacroModel::MacroModel(int macro_states, int actions)
    : actions_(actions), pairs_(static_cast<std::size_t>(macro_states) * static_cast<std::size_t>(actions)) {}

void MacroModel::add(const MacroTransition& transition) {
  Pair& pair = pairs_[static_cast<std::size_t>(transition.macro.macro_state) * actions_ +
                      static_cast<std::size_t>(transition.macro.action)];
  ++pair.count;
  pair.reward_sum += transition.macro.reward;
  if (transition.next_macro_state < 0) return;  // the goal: nothing to bootstrap from
  for (Outcome& outcome : pair.outcomes) {
    if (outcome.next_macro_state == transition.next_macro_state &&
        outcome.next_choices == transition.next_choices) {
      outcome.discount_sum += transition.macro.discount;
      return;
    }
  }
  pair.outcomes.push_back({transition.next_macro_state, transition.next_choices, transition.macro.discount});
}

double MacroModel::value(const Pair& pair, const QTable& q) const {
  double sum = pair.reward_sum;
  for (const Outcome& outcome : pair.outcomes) {
    sum += outcome.discount_sum * max_value_among(q, outcome.next_macro_state, outcome.next_choices);
  }
  return sum / static_cast<double>(pair.count);
}

int MacroModel::plan(QTable& q) const {
  for (int sweep = 1; sweep <= max_sweeps; ++sweep) {
    double change = 0.0;
    for (std::size_t index = 0; index < pairs_.size(); ++index) {
      const Pair& pair = pairs_[index];
      if (pair.count == 0) continue;
      double& entry =
          q(static_cast<Eigen::Index>(index / actions_), static_cast<Eigen::Index>(index % actions_));
      const double updated = value(pair, q);
      change = std::max(change, std::abs(updated - entry));
      entry = updated;
    }
    if (change <= tolerance) return sweep;
  }
  return max_sweeps;
}

long long MacroModel::count(int macro_state, int action) const {
  return pairs_[static_cast<std::size_t>(macro_state) * actions_ + static_cast<std::size_t>(action)].count;
}

}  // namespace cfq::learning
