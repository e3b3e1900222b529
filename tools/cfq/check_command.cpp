// cfq check FILE [--sample N]: validation, |S|, |A|, |M| and the discretisation constraints of Section 2.2.
#include <iostream>
#include <memory>

#include "cfq/discretisation/constraints.hpp"
#include "cfq/discretisation/macro_states.hpp"
#include "cfq/scenario/loader.hpp"
#include "cfq/world/environment.hpp"
#include "cfq/world/sampling.hpp"
#include "commands.hpp"

namespace cfq::cli {

namespace {

struct CheckOptions {
  ScenarioOptions scenario;
  long long sample = 0;
};

bool report_sample(const std::shared_ptr<const world::Layout>& layout, long long decisions) {
  const auto environment = world::make_environment(layout);
  core::Random random(core::derive_seed(layout->scenario().seed, "check-sample", 0));
  const world::TransitionSample sample = world::sample_transitions(*environment, decisions, random);
  const bool holds = sample.violations == 0;
  std::cout << "  C2 sampled ("
            << (layout->scenario().physics.backend == scenario::Backend::grid ? "grid" : "box2d") << ", "
            << sample.decisions << " random decisions, " << sample.episodes
            << " episodes): " << (holds ? "holds" : "violated") << " (" << sample.violations
            << " transitions to a non-neighbour, " << sample.same_cell
            << " decisions ended in their own cell)\n";
  for (const std::string& example : sample.examples) std::cout << "      " << example << "\n";
  return holds;
}

int run(const CheckOptions& options) {
  bool all_hold = true;
  for (scenario::Scenario& s : scenario::load_scenarios(options.scenario.file, options.scenario.overrides)) {
    const std::string title = s.name + (s.variant != s.name ? ", variant " + s.variant : std::string());
    const auto layout = std::make_shared<const world::Layout>(std::move(s));
    const auto& lattice = layout->lattice();
    const auto macro =
        discretisation::MacroStates::build(lattice, layout->free_space(), layout->scenario().macro_states);
    const auto report = discretisation::check_constraints(lattice, layout->free_space(), macro);
    std::cout << "scenario " << title << ": " << discretisation::lattice_name(lattice.kind()) << " "
              << lattice.cols() << " x " << lattice.rows() << "\n|S| = " << lattice.num_cells() << " ("
              << layout->free_space().free_count() << " free), |M| = " << macro.count() << ", "
              << discretisation::to_text(report);
    all_hold = all_hold && report.all_hold();
    if (options.sample > 0) all_hold = report_sample(layout, options.sample) && all_hold;
    std::cout << "\n";
  }
  return all_hold ? 0 : 1;
}

}  // namespace

Subcommand add_check(CLI::App& app) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* command =
      app.add_subcommand("check", "Validate a scenario and report the discretisation constraints");
  add_scenario_options(*command, options->scenario);
  command
      ->add_option("--sample", options->sample, "also drive N random decisions and check C2 in the physics")
      ->check(CLI::NonNegativeNumber);
  return {command, [options] { return run(*options); }};
}

}  // namespace cfq::cli
