// Executing a plan's jobs over threads, and assembling the result from their outcomes (experiment/plan.hpp).
#pragma once

#include <functional>
#include <vector>

#include "cfq/experiment/live_curves.hpp"
#include "cfq/experiment/plan.hpp"

namespace cfq::experiment {

// What a job left: a learning run's record, or a Best-Q run's mean steps; `done` false when it was not run
// here (another rank's) or was stopped.
struct JobOutcome {
  bool done = false;
  RunRecord record;
  std::vector<EpisodeRow> episodes;  // when output.episodes
  double best_q_mean_steps = 0.0;
  double seconds = 0.0;  // thread time
};

// Runs the jobs of `plan` whose index `mine` accepts, over the plan's threads; each finished job is persisted
// at once (experiment/persist.hpp). Returns an outcome per job of plan.jobs. Stops early when options.stop is
// set; rethrows the failure of the lowest-numbered failed job. Given `live`, each block a run completes goes
// to it (curves.live.csv), and the progress reports the latest.
[[nodiscard]] std::vector<JobOutcome> execute_jobs(const Plan& plan, const RunnerOptions& options,
                                                   const std::function<bool(std::size_t)>& mine,
                                                   LiveCurves* live = nullptr);

// The result of the experiment from its plan and the outcomes of every job (complete when all are done).
[[nodiscard]] ExperimentResult assemble(Plan plan, const std::vector<JobOutcome>& outcomes,
                                        double wall_seconds);

}  // namespace cfq::experiment
