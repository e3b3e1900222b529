#include "cfq/experiment/execute.hpp"

#include <omp.h>

#include <algorithm>

#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>

#include "cfq/experiment/incidents.hpp"
#include "cfq/experiment/persist.hpp"
#include "cfq/learning/best_q.hpp"
#include "cfq/learning/learners.hpp"
#include "cfq/learning/make_agent.hpp"

namespace cfq::experiment {

namespace {

using Clock = std::chrono::steady_clock;

// Progress of the jobs under way, reported a few times a second from one thread at a time.
class ProgressReport {
 public:
  ProgressReport(const Progress& start, const RunnerOptions& options, const LiveCurves* live)
      : episodes_(start.episodes_done),
        runs_(start.runs_done),
        total_(start),
        options_(options),
        live_(live) {}

  void episode(long long count = 1) {
    episodes_ += count;
    tick();
  }
  void run() {
    ++runs_;
    tick();
  }
  void last() const {
    if (!options_.on_progress) return;
    Progress p;
    p.episodes_done = episodes_.load();
    p.episodes_total = total_.episodes_total;
    p.runs_done = runs_.load();
    p.runs_total = total_.runs_total;
    p.runs_resumed = total_.runs_resumed;
    if (live_ != nullptr) {
      if (const std::optional<LiveCurves::Latest> latest = live_->latest()) {
        p.latest_variant = latest->variant;
        p.latest_end_episode = latest->end_episode;
        p.latest_mean = latest->mean;
        p.latest_timed = latest->timed;
      }
    }
    options_.on_progress(p);
  }

 private:
  void tick() {
    if (!options_.on_progress) return;
    std::unique_lock<std::mutex> lock(report_, std::try_to_lock);
    if (!lock.owns_lock() || Clock::now() - last_report_ < std::chrono::milliseconds(200)) return;
    last_report_ = Clock::now();
    last();
  }

  std::atomic<long long> episodes_;
  std::atomic<int> runs_;
  Progress total_;
  const RunnerOptions& options_;
  const LiveCurves* live_;
  std::mutex report_;
  Clock::time_point last_report_ = Clock::now();
};

// One Best-Q run of a reference; persisted before it returns.
void execute_best_q(const Plan& plan, const Job& job, ProgressReport& progress, JobOutcome& outcome) {
  const scenario::Scenario& variant = plan.variants[job.variant];
  const Reference& reference = plan.references[job.reference];
  const auto& config = *variant.experiment.reference.best_q;
  const learning::BestQRun run = learning::best_q_run(plan.spaces[job.variant].layout, config,
                                                      core::derive_seed(variant.seed, "best-q", job.run));
  persist_best_q(run.mean_steps, reference, job.run);
  outcome.best_q_mean_steps = run.mean_steps;
  outcome.done = true;
  progress.episode(config.episodes + config.eval_episodes);
}

// experiment.evaluation's greedy episodes after learning (epsilon 0, learning nothing), drawn from an engine
// of their own so that the learning episodes are the same with or without them.
EpisodeMeans evaluate(learning::Agent& agent, world::Environment& environment, const VariantSpace& space,
                      int run, IncidentLog& incidents) {
  const scenario::Scenario& variant = space.layout->scenario();
  const int count = variant.experiment.evaluation;
  core::Random random(core::derive_seed(run_seed(variant, run), "evaluation", 0));
  RunRecorder recorder(count, count, count);
  for (int e = 0; e < count; ++e) {
    recorder.add(agent.greedy_episode(environment, random));
    incidents.observe("evaluation", e, environment, *space.macro_states);
  }
  return recorder.finish().final_window;
}

// One learning run; persisted (with, for run 0, what the figures show of it) before it returns. Not done when
// stopped.
void execute_run(const Plan& plan, const Job& job, const RunnerOptions& options, ProgressReport& progress,
                 LiveCurves* live, JobOutcome& outcome) {
  const scenario::Scenario& variant = plan.variants[job.variant];
  const VariantSpace& space = plan.spaces[job.variant];
  const learning::AgentContext context{space.layout, space.macro_states, space.flow};
  const auto agent = space.learner->traits.external ? options.external_agent(context, job.run)
                                                    : learning::make_agent(context);
  const auto environment = world::make_environment(space.layout);
  // Who chose each action, and the last decisions of every episode, for the incidents (episodes at the step
  // cap or stuck).
  environment->set_mode_source([&agent] { return agent->decision_mode(); });
  environment->keep_last_decisions(variant.output.last_decisions);
  IncidentLog incidents;
  core::Random random(run_seed(variant, job.run));
  RunRecorder recorder(variant.experiment.episodes, variant.experiment.block,
                       variant.experiment.final_window);
  for (long long e = 0; e < variant.experiment.episodes; ++e) {
    if (options.stop != nullptr && options.stop->load()) return;
    const learning::EpisodeStats stats = agent->learn_episode(*environment, random, e);
    const std::size_t blocks = recorder.blocks().size();
    recorder.add(stats);
    if (live != nullptr && recorder.blocks().size() > blocks)
      live->block(job.variant, job.run, recorder.blocks().back());
    incidents.observe("learning", e, *environment, *space.macro_states);
    if (variant.output.episodes) outcome.episodes.push_back(stats);
    progress.episode();
  }
  outcome.record = recorder.finish();
  if (variant.experiment.evaluation > 0) {
    if (options.stop != nullptr && options.stop->load()) return;
    outcome.record.evaluation = evaluate(*agent, *environment, space, job.run, incidents);
  }
  environment->set_mode_source(nullptr);  // the agent's lambda does not outlive this run
  if (job.run == 0) persist_first_run(*agent, variant, space, options.out);
  if (variant.output.episodes) persist_episodes(outcome.episodes, variant, space, job.run);
  save_incidents(incidents.incidents(), incidents_file(space.runs_dir, job.run));
  // The cache holds them beside the record, so that an output that takes the run from it has them too.
  if (!space.cache_dir.empty())
    save_incidents(incidents.incidents(), incidents_file(space.cache_dir, job.run));
  persist_run(outcome.record, space, job.run);  // after its episodes and incidents: a record on disk has them
  outcome.done = true;
}

}  // namespace

std::vector<JobOutcome> execute_jobs(const Plan& plan, const RunnerOptions& options,
                                     const std::function<bool(std::size_t)>& mine, LiveCurves* live) {
  std::vector<JobOutcome> outcomes(plan.jobs.size());
  ProgressReport progress(plan.progress, options, live);
  std::atomic<bool> halted{false};
  std::exception_ptr
      failure;  // of the lowest-numbered job that failed, so the same input gives the same error
  std::size_t failed_job = plan.jobs.size();
  const auto stopped = [&] { return halted.load() || (options.stop != nullptr && options.stop->load()); };

  // Box2D's lazily built contact table needs no step here: every Box2DWorld builds it under std::call_once
  // before its first b2World, whichever thread constructs it.
  // No more threads than jobs: results do not depend on the count, and idle threads cost their stacks.
  const int threads = std::max(1, std::min(plan.result.threads, static_cast<int>(plan.jobs.size())));
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t j = 0; j < plan.jobs.size(); ++j) {
    if (!mine(j) || stopped()) continue;
    const Job& job = plan.jobs[j];
    const auto job_start = Clock::now();
    try {
      if (job.reference >= 0) {
        execute_best_q(plan, job, progress, outcomes[j]);
      } else {
        execute_run(plan, job, options, progress, live, outcomes[j]);
      }
      if (outcomes[j].done) {
        if (live != nullptr && job.reference < 0)
          live->write();  // a run's end: its last block is in the file
        progress.run();
      }
    } catch (...) {
      // A failure keeps its type (an I/O error stays one); the other jobs stop at their next start.
#pragma omp critical(cfq_runner_failure)
      if (j < failed_job) {
        failure = std::current_exception();
        failed_job = j;
      }
      halted = true;
    }
    outcomes[j].seconds = std::chrono::duration<double>(Clock::now() - job_start).count();
  }
  if (failure) std::rethrow_exception(failure);
  progress.last();
  return outcomes;
}

ExperimentResult assemble(Plan plan, const std::vector<JobOutcome>& outcomes, double wall_seconds) {
  ExperimentResult result = std::move(plan.result);
  for (std::size_t j = 0; j < plan.jobs.size(); ++j) {
    const Job& job = plan.jobs[j];
    const JobOutcome& outcome = outcomes[j];
    if (!outcome.done) {
      result.complete = false;
      continue;
    }
    if (job.reference >= 0) {
      plan.references[job.reference].runs[job.run] = outcome.best_q_mean_steps;
      continue;
    }
    VariantResult& v = result.variants[job.variant];
    v.runs[job.run] = outcome.record;
    v.seconds += outcome.seconds;
    v.decisions += outcome.record.decisions;
  }
  for (const Reference& reference : plan.references) {
    for (const int v : reference.variants) result.variants[v].best_q_runs = reference.runs;
  }
  result.wall_seconds = wall_seconds;
  return result;
}

}  // namespace cfq::experiment
