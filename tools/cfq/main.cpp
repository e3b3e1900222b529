// The cfq command line: a thin layer over the library. Exit codes: 0 success, 1 a check failed, 2 invalid
// input.
#include <exception>
#include <iostream>

#include "cfq/scenario/error.hpp"
#include "commands.hpp"

namespace cfq::cli {

void add_scenario_options(CLI::App& command, ScenarioOptions& options) {
  command.add_option("file", options.file, "scenario YAML file")->required();
  command.add_option("--set", options.overrides, "override a scenario key: KEY.PATH=VALUE (repeatable)");
}

}  // namespace cfq::cli

int main(int argc, char** argv) {
  CLI::App app{"cfq: Compulsory Flow Q-Learning for robot navigation"};
  app.require_subcommand(1);
  const std::vector<cfq::cli::Subcommand> commands{cfq::cli::add_run(app), cfq::cli::add_compare(app),
                                                   cfq::cli::add_check(app), cfq::cli::add_simulate(app),
                                                   cfq::cli::add_flow(app), cfq::cli::add_map(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }

  try {
    for (const cfq::cli::Subcommand& command : commands) {
      if (command.app->parsed()) return command.run();
    }
  } catch (const cfq::scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cfq: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
