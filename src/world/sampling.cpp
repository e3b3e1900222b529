#include "cfq/world/sampling.hpp"

#include <sstream>

namespace cfq::world {

TransitionSample sample_transitions(Environment& environment, long long decisions, core::Random& random) {
  const auto& lattice = environment.layout().lattice();
  TransitionSample sample;
  Observation observation = environment.reset(random());
  sample.episodes = 1;
  for (long long i = 0; i < decisions; ++i) {
    const int action = static_cast<int>(random.below(static_cast<std::uint32_t>(environment.num_actions())));
    const StepResult step = environment.step(action);
    ++sample.decisions;
    const int from = observation.cell;
    const int to = step.observation.cell;
    bool neighbour = false;
    for (int a = 0; a < lattice.num_actions() && !neighbour; ++a)
      neighbour = lattice.neighbour(from, a) == to;
    if (to == from) {
      ++sample.same_cell;
    } else if (!neighbour && !step.restarted) {  // a cliff's reset is no transition
      ++sample.violations;
      if (sample.examples.size() < 5) {
        std::ostringstream out;
        out << "decision " << i << ": cell (" << lattice.col_of(from) << ", " << lattice.row_of(from)
            << ") -> (" << lattice.col_of(to) << ", " << lattice.row_of(to) << ") with action "
            << lattice.action_name(action);
        sample.examples.push_back(out.str());
      }
    }
    observation = step.observation;
    if (step.terminated || step.truncated) {
      observation = environment.reset();
      ++sample.episodes;
    }
  }
  return sample;
}

}  // namespace cfq::world
