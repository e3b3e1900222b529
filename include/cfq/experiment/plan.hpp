// An experiment in three steps that threads, MPI ranks and the Python module share: plan (here: what each
// variant shares, which runs are already on disk, the jobs that remain), execute (experiment/execute.hpp:
// jobs over threads, each persisted as it ends, experiment/persist.hpp), and assemble (the result from the
// plan and the jobs' outcomes). run_experiment is the three in one process.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "cfq/discretisation/macro_states.hpp"
#include "cfq/experiment/run_record.hpp"
#include "cfq/experiment/runner.hpp"
#include "cfq/learning/compulsory_flow.hpp"
#include "cfq/world/layout.hpp"

namespace cfq::experiment {

// What one variant's runs share: built once, read by every thread.
struct VariantSpace {
  const learning::Learner* learner =
      nullptr;  // learning.algorithm's entry, looked up once: its traits, factory
  std::shared_ptr<const world::Layout> layout;
  std::shared_ptr<const discretisation::MacroStates> macro_states;
  std::shared_ptr<const learning::CompulsoryFlow> flow;
  std::uint64_t fingerprint = 0;
  std::filesystem::path runs_dir;
  std::filesystem::path cache_dir;  // output.cache/runs/FINGERPRINT, when output.cache is set
};

// The "Best Q-learning" runs of one environment, shared by every variant (and, through output.cache, every
// output) with the same environment, learning parameters and Best-Q settings.
struct Reference {
  std::uint64_t key = 0;
  std::filesystem::path dir;
  std::vector<double> runs;
  std::vector<int> variants;
};

struct Job {
  int variant;  // for a Best-Q job: the first variant of its reference
  int run;
  int reference;  // -1 for a learning run, else the index of the Best-Q reference
};

struct Plan {
  std::vector<scenario::Scenario> variants;
  std::vector<VariantSpace> spaces;
  std::vector<Reference> references;
  std::vector<Job> jobs;    // the runs that remain, the longest (Best-Q) first
  ExperimentResult result;  // every variant with the runs already on disk; threads
  Progress progress;        // totals, and what the runs on disk count for
};

// What a run record of `variant` must hold (run_record.hpp): its episodes, blocks, final window and step cap.
[[nodiscard]] RecordShape record_shape_of(const scenario::Scenario& variant);

// Who plans: the writer prepares the folders (refuses an output that holds results without resume or force,
// removes stale records unless resuming, writes the flow maps) and says the warnings; a reader (another MPI
// rank, after the writer) only reads.
enum class PlanRole { writer, reader };

// Every variant's space and constraints first, then flows, records on disk and jobs. Throws OutputExists,
// std::invalid_argument (a python variant without an agent, --strict) before anything is written.
[[nodiscard]] Plan plan_experiment(const std::vector<scenario::Scenario>& variants,
                                   const RunnerOptions& options, PlanRole role = PlanRole::writer);

}  // namespace cfq::experiment
