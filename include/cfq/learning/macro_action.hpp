// The bookkeeping of Table 1 shared by Coarse Q-learning and CFQ-Learning: the macro-state entered (m at
// t^macro), the action chosen there (a^macro), the reward accumulated since, discounted from entry (R^macro),
// and the discount gamma^((t - t^macro) / time_unit).
#pragma once

#include "cfq/learning/q_table.hpp"
#include "cfq/world/environment.hpp"

namespace cfq::learning {

struct MacroAction {
  int macro_state = -1;
  int action = -1;
  double reward = 0.0;    // R^macro
  double discount = 1.0;  // gamma^((t - t^macro) / time_unit)
  long long steps = 0;    // S steps since entry

  void start(int m, int a) { *this = MacroAction{m, a}; }

  // Table 1, steps 1-2: r(s_tn, a_tn) is discounted from t^macro (the step's own reward is discounted from
  // t_n).
  void add(const world::StepResult& step) {
    reward += discount * step.reward;
    discount *= step.discount;
    ++steps;
  }
};

// One macro transition as Table 1's step 5 saw it: the macro action, the macro-state it ended in (< 0: the
// goal) and the actions R11 left open there. R13 replays them; R14's model counts them.
struct MacroTransition {
  MacroAction macro;
  int next_macro_state = -1;
  ActionSet next_choices = ~ActionSet{0};
};

// Table 1, step 5: Q(m, a^macro) += alpha [R^macro + gamma^(t - t^macro) max_a Q(m', a) - Q(m, a^macro)],
// with no bootstrap when the goal ended the episode (m' < 0); the max over the actions `next_choices` the
// agent may choose in m' (all of them unless a rule narrows them, CFQ's R11).
inline void update_macro(QTable& q, const MacroAction& macro, int next_macro_state, double alpha,
                         ActionSet next_choices = ~ActionSet{0}) {
  const double bootstrap =
      next_macro_state < 0 ? 0.0 : macro.discount * max_value_among(q, next_macro_state, next_choices);
  double& value = q(macro.macro_state, macro.action);
  value += alpha * (macro.reward + bootstrap - value);
}

}  // namespace cfq::learning
