// The subcommands of the cfq program. Each registers itself on the app; main runs the one that was parsed.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace cfq::experiment {
class MpiSession;
}

namespace cfq::cli {

// What main hands every command beside its options: the MPI job this process is a rank of, if any.
struct Context {
  const experiment::MpiSession* mpi = nullptr;
};

struct Subcommand {
  CLI::App* app;
  // Returns the process exit code. Throws ScenarioError on invalid input (exit code 2).
  std::function<int(const Context&)> run;
  bool distributed = false;  // runs over MPI ranks when started by mpirun (run, compare)
};

Subcommand add_check(CLI::App& app);
Subcommand add_init(CLI::App& app);
Subcommand add_simulate(CLI::App& app);
Subcommand add_flow(CLI::App& app);
Subcommand add_map(CLI::App& app);
Subcommand add_run(CLI::App& app);
Subcommand add_compare(CLI::App& app);
Subcommand add_report(CLI::App& app);
Subcommand add_replay(CLI::App& app);

// The scenario options every command takes: FILE and --set KEY.PATH=VALUE.
struct ScenarioOptions {
  std::string file;
  std::vector<std::string> overrides;
};
void add_scenario_options(CLI::App& command, ScenarioOptions& options);

}  // namespace cfq::cli
