#include "cfq/experiment/trace.hpp"

#include <iomanip>

#include "cfq/core/atomic_file.hpp"

namespace cfq::experiment {

Policy random_policy(int num_actions) {
  return [num_actions](const world::Observation&, core::Random& random) {
    return static_cast<int>(random.below(static_cast<std::uint32_t>(num_actions)));
  };
}

Policy constant_policy(int action) {
  return [action](const world::Observation&, core::Random&) { return action; };
}

TraceSummary write_trace(world::Environment& environment, const discretisation::MacroStates& macro_states,
                         const Policy& policy, long long episodes, std::uint64_t seed,
                         const std::filesystem::path& file) {
  core::AtomicFile out(file);
  std::ofstream& csv = out.stream();
  csv << "episode,t,x,y,vx,vy,cell,macro_state,patch,action,collided,reward\n" << std::setprecision(9);
  core::Random random(seed);
  TraceSummary summary;
  for (long long episode = 0; episode < episodes; ++episode) {
    world::Observation o = environment.reset(core::derive_seed(seed, "trace-episode", static_cast<std::uint64_t>(episode)));
    ++summary.episodes;
    while (true) {
      const int action = policy(o, random);
      const world::StepResult step = environment.step(action);
      ++summary.decisions;
      summary.collisions += step.collided ? 1 : 0;
      csv << episode << ',' << o.time << ',' << o.position.x() << ',' << o.position.y() << ',' << o.velocity.x() << ','
          << o.velocity.y() << ',' << o.cell << ',' << (o.cell >= 0 ? macro_states.of(o.cell) : -1) << ',' << o.patch
          << ',' << action << ',' << (step.collided ? 1 : 0) << ',' << step.reward << '\n';
      o = step.observation;
      if (step.terminated) ++summary.reached_goal;
      if (step.terminated || step.truncated) break;
    }
  }
  out.commit();
  return summary;
}

}  // namespace cfq::experiment
