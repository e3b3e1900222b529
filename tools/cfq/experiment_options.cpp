#include "experiment_options.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "cfq/experiment/outputs.hpp"
#include "cfq/experiment/request.hpp"
#ifdef CFQ_HAS_MPI
#include "cfq/experiment/distributed.hpp"
#endif

namespace cfq::cli {

namespace {

// Set by SIGINT or SIGTERM: a signal handler may only touch a lock-free atomic, so this one flag is global.
std::atomic<bool> stop_requested{false};

extern "C" void request_stop(int) {
  stop_requested = true;
}

std::string clock_text(double seconds) {
  const long long s = static_cast<long long>(seconds);
  char text[32];
  std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

// A bar redrawn in place on a terminal; plain lines every 10 seconds otherwise.
// The runs of one scenario file: over the MPI job's ranks when there is one, else in this process.
experiment::ExperimentResult run_variants(const std::vector<scenario::Scenario>& variants,
                                          const experiment::RunnerOptions& runner,
                                          const experiment::MpiSession* mpi) {
#ifdef CFQ_HAS_MPI
  if (mpi != nullptr) return experiment::run_experiment_distributed(variants, runner, *mpi);
#else
  (void)mpi;
#endif
  return experiment::run_experiment(variants, runner);
}

bool is_writer([[maybe_unused]] const experiment::MpiSession& mpi) {
#ifdef CFQ_HAS_MPI
  return mpi.writer();
#else
  return true;
#endif
}

std::function<void(const experiment::Progress&)> progress_reporter() {
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  const auto start = std::chrono::steady_clock::now();
  auto last_line = start;
  bool finished = false;      // the last line is printed once, though the runner may report the end twice
  long long first_done = -1;  // the episodes already done at the first report (resumed): not this run's rate
  return [terminal, start, last_line, finished, first_done](const experiment::Progress& p) mutable {
    if (finished) return;
    if (first_done < 0) first_done = p.episodes_done;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start).count();
    const double fraction =
        p.episodes_total > 0 ? static_cast<double>(p.episodes_done) / p.episodes_total : 1.0;
    const double rate = elapsed > 0.0 ? static_cast<double>(p.episodes_done - first_done) / elapsed : 0.0;
    const double left = rate > 0.0 ? static_cast<double>(p.episodes_total - p.episodes_done) / rate : 0.0;
    char resumed[48] = "";
    if (p.runs_resumed > 0) std::snprintf(resumed, sizeof resumed, " (%d resumed)", p.runs_resumed);
    // The latest block's mean (issue 34: nothing but the ETA was shown until the end).
    char latest[160] = "";
    if (!p.latest_variant.empty())
      std::snprintf(latest, sizeof latest, "  latest block: %.60s to episode %lld, %.*f %s",
                    p.latest_variant.c_str(), p.latest_end_episode, p.latest_timed ? 2 : 1, p.latest_mean,
                    p.latest_timed ? "s" : "steps");
    char text[360];
    std::snprintf(text, sizeof text, "%3.0f%%  runs %d/%d%s  %.0f episodes/s  %s left%s", 100.0 * fraction,
                  p.runs_done, p.runs_total, resumed, rate, clock_text(left).c_str(), latest);
    // Done when every job is: the last episodes are counted a moment before their run is.
    const bool done = p.episodes_done >= p.episodes_total && p.runs_done >= p.runs_total;
    finished = done;
    if (terminal) {
      const int width = 30;
      const int filled = static_cast<int>(fraction * width);
      std::fprintf(stderr, "\r[%s%s] %s  %s", std::string(filled, '#').c_str(),
                   std::string(width - filled, '.').c_str(), text, done ? "\n" : "");
    } else if (now - last_line >= std::chrono::seconds(10) || done) {
      last_line = now;
      std::fprintf(stderr, "cfq run: %s\n", text);
    }
  };
}

}  // namespace

void add_experiment_options(CLI::App& command, ExperimentOptions& options) {
  command.add_option("--set", options.overrides, "override a scenario key: KEY.PATH=VALUE (repeatable)");
  command.add_option("--variant", options.variants, "run only the variant of this name (repeatable)");
  command.add_option("--runs", options.runs, "runs per variant (experiment.runs)")
      ->check(CLI::Range(1, 1'000'000));
  command.add_option("--episodes", options.episodes, "episodes per run (experiment.episodes)")
      ->check(CLI::PositiveNumber);
  command.add_option("--threads", options.threads, "threads (0: experiment.threads; there 0 = all cores)")
      ->check(CLI::Range(0, scenario::max_threads));
  CLI::Option* resume =
      command.add_flag("--resume", options.resume, "keep the completed runs already in the output directory");
  command.add_flag("--force", options.force, "replace the results already in the output directory")
      ->excludes(resume);
  command.add_flag("--no-plots", options.no_plots, "do not draw the figures");
  command.add_flag("--quiet", options.quiet, "no progress on stderr");
  command.add_flag("--strict", options.strict,
                   "refuse macro-states that violate C1-C3 (cfq check shows them)");
}

std::optional<FileRun> run_file(const std::string& file, const std::filesystem::path& out,
                                const ExperimentOptions& options, bool below_out,
                                const experiment::MpiSession* mpi) {
  experiment::Request request{file, options.overrides, options.variants, std::nullopt, std::nullopt};
  if (options.no_plots) request.overrides.push_back("output.plots=false");
  if (options.runs > 0) request.runs = options.runs;
  if (options.episodes > 0) request.episodes = options.episodes;
  const experiment::LoadedRequest loaded = experiment::load_request(request);
  const std::vector<scenario::Scenario>& variants = loaded.variants;

  FileRun run;
  run.name = variants.front().name;
  run.out = out.empty() ? experiment::default_output(variants) : out;
  if (below_out) run.out /= run.name;
  run.plots = variants.front().output.plots;
  experiment::RunnerOptions runner;
  runner.out = run.out;
  runner.spaces = loaded.spaces;
  runner.threads = options.threads;
  runner.resume = options.resume;
  runner.force = options.force;
  runner.stop = &stop_requested;
  runner.strict = options.strict;
  runner.on_warning = [](const std::string& warning) { std::cerr << "cfq: warning: " << warning << "\n"; };
  if (!options.quiet) runner.on_progress = progress_reporter();
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  run.result = run_variants(variants, runner, mpi);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (mpi != nullptr && !is_writer(*mpi)) {
    run.writer = false;
    return run;
  }
  if (!run.result.complete) {
    std::cerr << "cfq: stopped; every completed run is kept in " << (run.out / "runs").string()
              << "; continue with --resume\n";
    return std::nullopt;
  }
  // With --variant, the file's other variants whose runs are all on disk stay in the outputs (issue 34: they
  // vanished from summary.json, the curves and the report).
  if (!loaded.others.empty())
    run.result = experiment::with_kept(std::move(run.result),
                                       experiment::kept_variants(loaded.others, runner), loaded.order);
  experiment::write_outputs(run.result, run.out);
  return run;
}

}  // namespace cfq::cli
