// cfq simulate FILE --policy random --episodes N --trace trace.csv: run a policy and write its trajectory.
#include <iostream>
#include <memory>

#include "cfq/discretisation/macro_states.hpp"
#include "cfq/experiment/trace.hpp"
#include "cfq/scenario/loader.hpp"
#include "cfq/world/environment.hpp"
#include "commands.hpp"

namespace cfq::cli {

namespace {

struct SimulateOptions {
  ScenarioOptions scenario;
  std::string policy = "random";
  long long episodes = 1;
  std::string trace = "trace.csv";
};

// random | constant:A (always action A, 0-based in the lattice's action order).
experiment::Policy make_policy(const std::string& name, int num_actions) {
  if (name == "random") return experiment::random_policy(num_actions);
  if (name.rfind("constant:", 0) == 0) {
    const int action = std::stoi(name.substr(9));
    if (action < 0 || action >= num_actions) {
      throw std::invalid_argument("--policy " + name + ": the action must be in [0, " + std::to_string(num_actions) + ")");
    }
    return experiment::constant_policy(action);
  }
  throw std::invalid_argument("--policy " + name + ": expected random or constant:A");
}

int run(const SimulateOptions& options) {
  std::vector<scenario::Scenario> scenarios = scenario::load_scenarios(options.scenario.file, options.scenario.overrides);
  if (scenarios.size() > 1) {
    std::cerr << "cfq simulate: the scenario has " << scenarios.size() << " variants; simulating the first, '"
              << scenarios.front().variant << "'\n";
  }
  const auto layout = std::make_shared<const world::Layout>(std::move(scenarios.front()));
  const auto macro = discretisation::MacroStates::build(layout->lattice(), layout->free_space(),
                                                        layout->scenario().macro_states);
  const auto environment = world::make_environment(layout);
  const experiment::Policy policy = make_policy(options.policy, environment->num_actions());
  const std::uint64_t seed = core::derive_seed(layout->scenario().seed, "simulate", 0);
  const auto summary = experiment::write_trace(*environment, macro, policy, options.episodes, seed, options.trace);
  std::cout << "wrote " << options.trace << ": " << summary.episodes << " episodes, " << summary.decisions
            << " decisions, " << summary.reached_goal << " reached the goal, " << summary.collisions
            << " decisions with a collision\n";
  return 0;
}

}  // namespace

Subcommand add_simulate(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* command = app.add_subcommand("simulate", "Run a policy on a scenario and write a trajectory trace");
  add_scenario_options(*command, options->scenario);
  command->add_option("--policy", options->policy, "random, or constant:A (always action A)");
  command->add_option("--episodes", options->episodes, "number of episodes")->check(CLI::PositiveNumber);
  command->add_option("--trace", options->trace, "CSV file to write");
  return {command, [options] { return run(*options); }};
}

}  // namespace cfq::cli
