#include "cfq/learning/make_agent.hpp"

#include <stdexcept>

#include "cfq/learning/cfq_learning.hpp"
#include "cfq/learning/coarse_q_learning.hpp"
#include "cfq/learning/planner.hpp"
#include "cfq/learning/q_learning.hpp"

namespace cfq::learning {

std::shared_ptr<const discretisation::MacroStates> make_macro_states(const world::Layout& layout) {
  return std::make_shared<const discretisation::MacroStates>(discretisation::MacroStates::build(
      layout.lattice(), layout.free_space(), layout.scenario().macro_states));
}

CompulsoryFlow make_online_flow(const world::Layout& layout) {
  const auto& learning = layout.scenario().learning;
  CompulsoryFlow flow(layout.lattice(), learning.flow.n_min, learning.cfq.pi_tf);
  flow.fill(learning.flow.n_min + learning.flow.online_epsilon);
  return flow;
}

std::unique_ptr<Agent> make_agent(const AgentContext& context) {
  const world::Layout& layout = *context.layout;
  const auto& learning = layout.scenario().learning;
  const Schedule alpha("learning.alpha", learning.alpha.initial, learning.alpha.decay, false);
  const Schedule epsilon("learning.epsilon", learning.epsilon.initial, learning.epsilon.decay, true);
  const int num_actions = layout.lattice().num_actions();
  switch (learning.algorithm) {
    case scenario::Algorithm::q:
      return std::make_unique<QLearning>(layout.lattice().num_cells(), num_actions, alpha, epsilon);
    case scenario::Algorithm::coarse_q:
      return std::make_unique<CoarseQLearning>(context.macro_states, num_actions, alpha, epsilon);
    case scenario::Algorithm::cfq:
    case scenario::Algorithm::cfq_online: {
      CfqParameters parameters;
      parameters.check_entry = learning.cfq.check_entry;
      parameters.flow_only_in_rtf = learning.cfq.flow_only_in_rtf;
      parameters.guard = learning.cfq.guard;
      parameters.macro_timeout =
          learning.cfq.macro_timeout
              ? std::vector<long long>(context.macro_states->count(), *learning.cfq.macro_timeout)
              : automatic_macro_timeouts(layout.lattice(), *context.macro_states);
      parameters.flow_gamma = learning.flow.gamma;
      parameters.flow_alpha = learning.flow.alpha;
      if (learning.algorithm == scenario::Algorithm::cfq_online) {
        return std::make_unique<CfqLearning>(context.macro_states, make_online_flow(layout), parameters,
                                             alpha, epsilon);
      }
      if (!context.flow) throw std::invalid_argument("off-line CFQ needs a flow");
      return std::make_unique<CfqLearning>(context.macro_states, context.flow, parameters, alpha, epsilon);
    }
    case scenario::Algorithm::planner:
      return std::make_unique<Planner>(context.layout);
  }
  throw std::logic_error("unknown algorithm");
}

}  // namespace cfq::learning
