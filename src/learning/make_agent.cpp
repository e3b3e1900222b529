#include "cfq/learning/make_agent.hpp"

#include "cfq/learning/cfq_settings.hpp"
#include "cfq/learning/flow_learning.hpp"
#include "cfq/learning/learners.hpp"

namespace cfq::learning {

CompulsoryFlow make_online_flow(const world::Layout& layout) {
  const auto& learning = layout.scenario().learning;
  CompulsoryFlow flow = learning.flow.source == scenario::FlowSource::file
                            ? CompulsoryFlow::load(learning.flow.file, layout, learning.flow.n_min,
                                                   learning.cfq.pi_tf, layout.map_digest())
                            : CompulsoryFlow(layout, learning.flow.n_min, learning.cfq.pi_tf);
  if (learning.flow.source != scenario::FlowSource::file) {
    flow.set_map_digest(layout.map_digest());
    flow.fill(learning.flow.n_min + learning.flow.online_epsilon);
  }
  // The robot has not sensed the map: every straight run is taken to be clear until a move says otherwise.
  flow.set_runs(StraightRuns(layout.num_flow_states(), layout.num_actions(), StraightRuns::cap));
  flow.set_gate_width(flow_gate_width(layout));
  return flow;
}

std::unique_ptr<Agent> make_agent(const AgentContext& context) {
  return learner(context.layout->scenario().learning.algorithm).make(context);
}

}  // namespace cfq::learning
