// What `cfq run` and `cfq compare` share: the experiment options and running one scenario file to its
// outputs.
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cfq/experiment/runner.hpp"

namespace cfq::cli {

struct ExperimentOptions {
  std::vector<std::string> overrides;
  int runs = 0;
  long long episodes = 0;
  int threads = 0;
  bool resume = false;
  bool force = false;
  bool no_plots = false;
  bool quiet = false;
  bool strict = false;  // refuse variants whose macro-states violate C1-C3
};

// --set, --runs, --episodes, --threads, --resume, --no-plots, --quiet, --strict.
void add_experiment_options(CLI::App& command, ExperimentOptions& options);

struct FileRun {
  std::string name;  // the scenario's name
  std::filesystem::path out;
  experiment::ExperimentResult result;
  bool plots = true;
};

// Runs every variant of `file` into `out` (empty: the scenario's output.dir; with `below_out`, out/NAME for
// the scenario's name) and writes its outputs; nothing when stopped by a signal (the completed runs stay on
// disk).
[[nodiscard]] std::optional<FileRun> run_file(const std::string& file, const std::filesystem::path& out,
                                              const ExperimentOptions& options, bool below_out = false);

}  // namespace cfq::cli
