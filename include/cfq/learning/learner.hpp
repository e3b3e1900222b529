// What a learner is to the layers around it: a name (the value of learning.algorithm), its traits, and a
// factory. The loader, the runner, the outputs and `cfq simulate` ask a learner's traits instead of comparing
// names; a new learner is its own files plus one line in learning/learners.cpp.
#pragma once

#include <functional>
#include <memory>
#include <string_view>

#include "cfq/discretisation/macro_states.hpp"
#include "cfq/learning/agent.hpp"
#include "cfq/learning/compulsory_flow.hpp"
#include "cfq/world/layout.hpp"

namespace cfq::learning {

// What one environment shares with every learner built on it.
struct AgentContext {
  std::shared_ptr<const world::Layout> layout;
  std::shared_ptr<const discretisation::MacroStates> macro_states;
  std::shared_ptr<const CompulsoryFlow> flow;  // when needs_precomputed_flow: computed once per environment
};

struct LearnerTraits {
  bool tables_on_macro_states = false;  // its Q table is over M (else over S, or it has none)
  bool needs_precomputed_flow = false;  // it is given N_TF before it starts (learning.flow.source)
  bool writes_tables = true;  // save_tables writes q.txt (and flow.txt): cell maps and replays exist
  bool external = false;      // supplied at run time by the caller (a Python class, cfq.run(agent=))
  // Its macro actions are the lattice's directions, steered into a differential drive's commands (CFQ's, D1);
  // else its table's actions are the layout's S-level actions.
  bool acts_in_directions = false;
  // It plans on the map and learns nothing: a reference the learners are measured against (the report's
  // "against" column, docs/results.md).
  bool plans = false;
};

// The shape of the Q table a learner with these traits saves (q.txt) for the layout: rows over S or M,
// columns its actions.
struct TableShape {
  int rows, cols;
};
[[nodiscard]] inline TableShape table_shape(const LearnerTraits& traits, const world::Layout& layout,
                                            const discretisation::MacroStates& macro_states) {
  return {traits.tables_on_macro_states ? macro_states.count() : layout.num_states(),
          traits.acts_in_directions ? layout.lattice().num_actions() : layout.num_actions()};
}

using LearnerFactory = std::function<std::unique_ptr<Agent>(const AgentContext&)>;

// One setting as a learner uses it: the scenario's key, what the file gave ("auto" or a value), the value
// used, and why (learning/cfq_settings resolves them). `unused`: given a value other than its default, but
// not used under the resolved settings (said as a warning).
struct ResolvedSetting {
  std::string key;
  std::string given;
  std::string value;
  std::string reason;
  bool unused = false;
};
using SettingsReport = std::vector<ResolvedSetting> (*)(const AgentContext&);

struct Learner {
  std::string_view name;     // learning.algorithm's value
  std::string_view summary;  // one line for --help and the docs
  LearnerTraits traits;
  LearnerFactory make;
  SettingsReport settings = nullptr;  // its resolved settings (summary.json, config.yaml, cfq check), if any
};

}  // namespace cfq::learning
