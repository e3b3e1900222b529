// The experiment runner: every variant x run, spread over threads with OpenMP. Each run's seed is derived
// from (scenario seed, variant name, run index) and each run writes its own record, so every output is the
// same bytes whatever the thread count, and an interrupted experiment resumes where it stopped.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "cfq/core/folder_lock.hpp"
#include "cfq/experiment/run_record.hpp"
#include "cfq/experiment/spaces.hpp"
#include "cfq/learning/learner.hpp"
#include "cfq/scenario/config.hpp"

namespace cfq::experiment {

// An output directory that already holds results, without --resume or --force (exit 2 in the CLI).
class OutputExists : public std::invalid_argument {
 public:
  explicit OutputExists(const std::filesystem::path& out)
      : std::invalid_argument("output directory '" + out.string() +
                              "' already holds results: --resume continues them, --force replaces them") {}
};

struct Progress {
  long long episodes_done = 0;
  long long episodes_total = 0;
  int runs_done = 0;
  int runs_total = 0;
  int runs_resumed = 0;  // of runs_done, those kept from an earlier run (--resume) rather than computed
  // The latest block completed (none yet: latest_variant empty): its variant, last episode and mean over the
  // block, time where time is continuous (latest_timed), else steps.
  std::string latest_variant;
  long long latest_end_episode = 0;
  double latest_mean = 0.0;
  bool latest_timed = false;
};

struct RunnerOptions {
  std::filesystem::path out;
  int threads = 0;      // 0 = experiment.threads of the first variant, and 0 there = all cores; at most
                        // scenario::max_threads
  bool resume = false;  // keep the run records already in `out` (of the same configuration)
  bool force =
      false;  // replace the results already in `out`; without it or `resume`, such an `out` is refused
  std::function<void(const Progress&)> on_progress;  // called from one thread at a time, a few times a second
  std::function<void(const std::string&)> on_warning;  // called as a warning arises (also kept in the result)
  bool strict = false;  // refuse (std::invalid_argument) macro-states that violate C1-C3, before any work
  const std::atomic<bool>* stop = nullptr;  // set (by a signal handler) to stop after the runs under way
  // The agent of a run of a variant whose learner is external (learning.algorithm: python), e.g. a Python
  // class through cfq.run(agent=...); called from the runner's threads. Without it such a variant is refused
  // before any work.
  std::function<std::unique_ptr<learning::Agent>(const learning::AgentContext&, int run)> external_agent;
  // The spaces the front door built for these variants (experiment::load_request): taken, not built again.
  // A variant without one (a scenario changed after loading) gets its own.
  std::shared_ptr<const Spaces> spaces;
  // The backends a variant's space is built with when it has none; null: world::builtin_backends(). Must
  // outlive the run.
  const world::BackendRegistry* backends = nullptr;
};

struct VariantResult {
  scenario::Scenario scenario;
  learning::LearnerTraits learner_traits;  // its learner's (learning/learner.hpp), as the plan found them
  world::BackendTraits backend_traits;     // its backend's (world/backend.hpp)
  double stuck_time = 0.0;                 // experiment.stuck_time resolved (world::Layout::stuck_time)
  std::vector<learning::ResolvedSetting> resolved;  // its learner's settings, every auto resolved
  int states = 0;
  int free_states = 0;
  int macro_states = 0;
  int actions = 0;
  std::vector<RunRecord> runs;  // in run order
  std::optional<double> optimal_mean_steps;
  std::vector<double> best_q_runs;  // the mean steps of each Best-Q run of its reference
  double seconds = 0.0;             // thread time spent in this variant's runs (this session)
  long long decisions = 0;          // decisions in this session's runs
};

struct ExperimentResult {
  std::vector<VariantResult> variants;
  bool complete = true;  // false when stopped: some runs are missing
  int threads = 1;
  double wall_seconds = 0.0;
  double plan_seconds = 0.0;  // the serial set-up: spaces, flows, optima, records on disk (docs/cluster.md)
  int runs_resumed = 0;
  std::vector<std::string> warnings;  // what a user should know: macro-states that violate C1-C3, run records
                                      // that were unusable and redone
  // Held from the plan until write_outputs has written the outputs, or until the result (and every copy) is
  // gone: no other run starts on the output folder in between (core::FolderLock). Empty on an MPI rank that
  // does not write.
  std::shared_ptr<core::FolderLock> folder_lock;
};

// The seed of run `run` of a variant.
[[nodiscard]] std::uint64_t run_seed(const scenario::Scenario& variant, int run);
// A hash of everything in a variant that changes its results (not runs, threads or output): records of
// another fingerprint are not resumed.
[[nodiscard]] std::uint64_t fingerprint(const scenario::Scenario& variant);
// The key of a variant's Best-Q reference: variants with the same environment, learning parameters and Best-Q
// settings share one set of Best-Q runs (in output.cache, when set, across outputs).
[[nodiscard]] std::uint64_t best_q_key(const scenario::Scenario& variant);

// True when `out` holds the results of an experiment: curves.csv, summary.json or run records.
[[nodiscard]] bool holds_results(const std::filesystem::path& out);

// The variants whose every run (and Best-Q run) is already in options.out with their configuration, as a
// run would assemble them, without running, writing or locking anything; the others are left out. For the
// variants of a file that a run did not choose (cfq run --variant), so that its outputs go on holding them.
[[nodiscard]] std::vector<VariantResult> kept_variants(const std::vector<scenario::Scenario>& variants,
                                                       const RunnerOptions& options);

// The result with the kept variants beside its own, in `order` (variant names, the file's order).
[[nodiscard]] ExperimentResult with_kept(ExperimentResult result, std::vector<VariantResult> kept,
                                         const std::vector<std::string>& order);

// Throws core::FolderInUse when another process runs on `out`, OutputExists when `out` holds results and
// neither `resume` nor `force` is set.
[[nodiscard]] ExperimentResult run_experiment(const std::vector<scenario::Scenario>& variants,
                                              const RunnerOptions& options);

}  // namespace cfq::experiment
