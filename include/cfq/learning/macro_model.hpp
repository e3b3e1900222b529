// Reading R14 (learning.cfq.planning: model; docs/algorithms.md): the empirical model of the macro
// transitions seen so far, and value iteration of Q(m, a) on it. For each (m, a^macro) it keeps how often it
// ended, the sum of its R^macro and, per outcome (the macro-state m' it ended in and the actions R11 left
// open there), the sum of its discounts gamma^(t - t^macro); Table 1's step-5 target averaged over all of
// them is
//   Q(m, a) = (sum R^macro + sum_outcomes (sum gamma^tau) max_{a' in choices} Q(m', a')) / n(m, a),
// a certainty-equivalent Table 1 (Dyna with a full model, Sutton 1990). A macro transition depends on where
// the macro action began and on the flow, not on the policy that chose it, so every one seen stays a sample
// of it.
#pragma once

#include <cstddef>
#include <vector>

#include "cfq/learning/macro_action.hpp"
#include "cfq/learning/q_table.hpp"

namespace cfq::learning {

class MacroModel {
 public:
  // Value iteration stops when no value changed by more than this (values are costs of the order of the
  // episode's time units) or after max_sweeps sweeps.
  static constexpr double tolerance = 1e-6;
  static constexpr int max_sweeps = 200;

  MacroModel(int macro_states, int actions);

  void add(const MacroTransition& transition);
  // Sets Q(m, a) of every pair seen to the model's value, sweeping in place (Gauss-Seidel) until it settles;
  // a pair never seen keeps its value (Table 1's zero: untried actions still look best). Returns the sweeps.
  int plan(QTable& q) const;

  [[nodiscard]] long long count(int macro_state, int action) const;

 private:
  struct Outcome {
    int next_macro_state;
    ActionSet next_choices;
    double discount_sum;
  };
  struct Pair {
    long long count = 0;
    double reward_sum = 0.0;
    std::vector<Outcome> outcomes;  // distinct (m', choices); the goal adds none
  };
  [[nodiscard]] double value(const Pair& pair, const QTable& q) const;

  int actions_;
  std::vector<Pair> pairs_;  // macro-state-major
};

}  // namespace cfq::learning
