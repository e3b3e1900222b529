// The cfq command line: a thin layer over the library. Exit codes: 0 success, 1 a check failed, 2 invalid input.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cfq/discretisation/constraints.hpp"
#include "cfq/discretisation/free_space.hpp"
#include "cfq/discretisation/lattice.hpp"
#include "cfq/discretisation/macro_states.hpp"
#include "cfq/scenario/error.hpp"
#include "cfq/scenario/loader.hpp"

namespace {

struct CheckOptions {
  std::string file;
  std::vector<std::string> overrides;
};

int run_check(const CheckOptions& options) {
  using namespace cfq;
  const std::vector<scenario::Scenario> scenarios = scenario::load_scenarios(options.file, options.overrides);
  bool all_hold = true;
  for (const scenario::Scenario& s : scenarios) {
    const discretisation::Lattice lattice = discretisation::Lattice::from(s);
    const discretisation::FreeSpace free_space(lattice, s.world);
    const auto macro = discretisation::MacroStates::build(lattice, free_space, s.macro_states);
    const discretisation::ConstraintReport report = discretisation::check_constraints(lattice, free_space, macro);
    std::cout << "scenario " << s.name << (s.variant != s.name ? ", variant " + s.variant : std::string()) << ": "
              << discretisation::lattice_name(lattice.kind()) << " " << lattice.cols() << " x " << lattice.rows()
              << "\n|S| = " << lattice.num_cells() << " (" << free_space.free_count() << " free), |M| = "
              << macro.count() << ", ";
    std::cout << discretisation::to_text(report) << "\n";
    all_hold = all_hold && report.all_hold();
  }
  return all_hold ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cfq: Compulsory Flow Q-Learning for robot navigation"};
  app.require_subcommand(1);

  CheckOptions check;
  CLI::App* check_command = app.add_subcommand("check", "Validate a scenario and report the discretisation constraints");
  check_command->add_option("file", check.file, "scenario YAML file")->required();
  check_command->add_option("--set", check.overrides, "override KEY.PATH=VALUE (repeatable)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }

  try {
    if (check_command->parsed()) return run_check(check);
  } catch (const cfq::scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cfq: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
