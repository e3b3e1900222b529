// The cfq command line: a thin layer over the library. Exit codes: 0 success, 1 a check failed, 2 invalid
// input, 3 an I/O failure, 4 an internal error, 130 stopped by a signal.
#include <algorithm>
#include <csignal>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "cfq/core/io_error.hpp"
#ifdef CFQ_HAS_MPI
#include <optional>

#include "cfq/experiment/distributed.hpp"
#endif
#include "cfq/scenario/error.hpp"
#include "commands.hpp"

namespace cfq::cli {

void add_scenario_options(CLI::App& command, ScenarioOptions& options) {
  command.add_option("file", options.file, "scenario YAML file")->required();
  command.add_option("--set", options.overrides, "override a scenario key: KEY.PATH=VALUE (repeatable)");
}

}  // namespace cfq::cli

namespace {

// The exit codes, documented in the README: 0 success, 1 a check failed, 2 invalid input, 3 an I/O failure,
// 4 an internal error, 130 stopped by a signal.
constexpr int exit_invalid_input = 2;
constexpr int exit_io_error = 3;
constexpr int exit_internal_error = 4;

}  // namespace

int main(int argc, char** argv) {
  // A reader that goes away (`cfq flow FILE | head -1`) must not kill a run before its outputs and figures
  // are written: with SIGPIPE ignored, writes to the closed pipe fail quietly and the work goes on to its
  // end.
  std::signal(SIGPIPE, SIG_IGN);
  CLI::App app{"cfq: Compulsory Flow Q-Learning for robot navigation"};
  app.require_subcommand(1);
  const std::vector<cfq::cli::Subcommand> commands{
      cfq::cli::add_run(app),  cfq::cli::add_compare(app),  cfq::cli::add_check(app),
      cfq::cli::add_init(app), cfq::cli::add_simulate(app), cfq::cli::add_flow(app),
      cfq::cli::add_map(app),  cfq::cli::add_report(app),   cfq::cli::add_replay(app)};

  app.set_version_flag("--version", "cfq " CFQ_VERSION);
  if (argc > 1 && argv[1][0] != '-') {
    const std::string name = argv[1];
    const bool known = std::any_of(commands.begin(), commands.end(),
                                   [&](const cfq::cli::Subcommand& c) { return c.app->get_name() == name; });
    if (!known) {
      std::string names;
      for (const cfq::cli::Subcommand& c : commands) names += (names.empty() ? "" : ", ") + c.app->get_name();
      std::cerr << "cfq: unknown subcommand '" << name << "' (one of " << names << ")\n";
      return exit_invalid_input;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, as every other error: what is wrong, and where to look.
    std::cerr << "cfq: " << e.what() << " (cfq --help)\n";
    return exit_invalid_input;
  }

  // A rank of an MPI job (mpirun -np N cfq run ...): MPI lives as long as main, past the error messages.
#ifdef CFQ_HAS_MPI
  std::optional<cfq::experiment::MpiSession> mpi;
#endif
  try {
    for (const cfq::cli::Subcommand& command : commands) {
      if (!command.app->parsed()) continue;
      cfq::cli::Context context;
#ifdef CFQ_HAS_MPI
      if (command.distributed && cfq::experiment::MpiSession::launched_by_mpi()) context.mpi = &mpi.emplace();
#endif
      return command.run(context);
    }
  } catch (const cfq::scenario::ScenarioError& e) {
    // Every rank of an MPI job reads the same input and meets the same error: rank 0 says it.
#ifdef CFQ_HAS_MPI
    if (mpi && mpi->rank() != 0) return exit_invalid_input;
#endif
    std::cerr << e.what() << "\n";
    return exit_invalid_input;
  } catch (const cfq::core::IoError& e) {
    std::cerr << "cfq: " << e.what() << "\n";
    return exit_io_error;
  } catch (const std::filesystem::filesystem_error& e) {  // a folder that cannot be made or listed
    std::cerr << "cfq: cannot use '" << e.path1().string() << "': " << e.code().message() << "\n";
    return exit_io_error;
  } catch (const std::bad_alloc&) {
    std::cerr << "cfq: internal error: out of memory (a bug: an input should have been refused first)\n";
    return exit_internal_error;
  } catch (const std::invalid_argument& e) {  // the library's refusal of an input it was handed
    std::cerr << "cfq: " << e.what() << "\n";
    return exit_invalid_input;
  } catch (const std::logic_error& e) {
    std::cerr << "cfq: internal error (a bug, please report it): " << e.what() << "\n";
    return exit_internal_error;
  } catch (const std::exception& e) {
    std::cerr << "cfq: " << e.what() << "\n";
    return exit_invalid_input;
  }
  return 0;
}
