// What `cfq run` and `cfq compare` share: the experiment options and running one scenario file to its
// outputs.
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cfq/experiment/runner.hpp"

namespace cfq::experiment {
class MpiSession;  // experiment/distributed.hpp, when built with MPI
}

namespace cfq::cli {

struct ExperimentOptions {
  std::vector<std::string> overrides;
  std::vector<std::string> variants;  // --variant: only these (all when empty)
  int runs = 0;
  long long episodes = 0;
  int threads = 0;
  bool resume = false;
  bool force = false;
  bool no_plots = false;
  bool quiet = false;
  bool strict = false;  // refuse variants whose macro-states violate C1-C3
};

// --set, --variant, --runs, --episodes, --threads, --resume, --no-plots, --quiet, --strict.
void add_experiment_options(CLI::App& command, ExperimentOptions& options);

struct FileRun {
  std::string name;  // the scenario's name
  std::filesystem::path out;
  experiment::ExperimentResult result;
  bool plots = true;
  bool writer = true;  // false on the MPI ranks other than 0: they ran their share, rank 0 wrote the outputs
};

// Runs every variant of `file` into `out` (empty: the scenario's output.dir; with `below_out`, out/NAME for
// the scenario's name) and writes its outputs; nothing when stopped by a signal (the completed runs stay on
// disk).
// With `mpi`, the runs are spread over the MPI job's ranks (experiment/distributed.hpp).
[[nodiscard]] std::optional<FileRun> run_file(const std::string& file, const std::filesystem::path& out,
                                              const ExperimentOptions& options, bool below_out = false,
                                              const experiment::MpiSession* mpi = nullptr);

}  // namespace cfq::cli
