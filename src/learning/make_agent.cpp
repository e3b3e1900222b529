#include "cfq/learning/make_agent.hpp"

#include "cfq/learning/cfq_settings.hpp"
#include "cfq/learning/flow_learning.hpp"
#include "cfq/learning/learners.hpp"

namespace cfq::learning {

scenario::MacroStatesConfig macro_states_config(const world::Layout& layout) {
  const scenario::Scenario& scenario = layout.scenario();
  scenario::MacroStatesConfig config = scenario.macro_states;
  if (config.auto_target_from_run) {
    config.auto_target = scenario::automatic_macro_target(
        scenario.experiment.episodes, macro_planning(layout) == scenario::MacroPlanning::model);
  }
  return config;
}

std::shared_ptr<const discretisation::MacroStates> make_macro_states(const world::Layout& layout) {
  return std::make_shared<const discretisation::MacroStates>(discretisation::MacroStates::build(
      layout.lattice(), layout.free_space(), macro_states_config(layout), layout.goal_cells()));
}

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
