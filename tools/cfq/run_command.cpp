// cfq run FILE: the main job. Every variant x run of a scenario, the outputs of docs/reproduction.md, the figures.
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cfq/experiment/outputs.hpp"
#include "cfq/experiment/runner.hpp"
#include "cfq/scenario/loader.hpp"
#include "commands.hpp"
#include "plots.hpp"

namespace cfq::cli {

namespace {

// Set by SIGINT or SIGTERM: a signal handler can only touch a lock-free atomic, so this one flag is global.
std::atomic<bool> stop_requested{false};

extern "C" void request_stop(int) { stop_requested = true; }

struct RunOptions {
  ScenarioOptions scenario;
  int runs = 0;
  long long episodes = 0;
  int threads = 0;
  std::string out;
  bool resume = false;
  bool no_plots = false;
  bool quiet = false;
};

std::string clock_text(double seconds) {
  const long long s = static_cast<long long>(seconds);
  char text[32];
  std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

// A bar redrawn in place on a terminal; plain lines every 10 seconds otherwise.
std::function<void(const experiment::Progress&)> progress_reporter() {
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  const auto start = std::chrono::steady_clock::now();
  auto last_line = start;
  return [terminal, start, last_line](const experiment::Progress& p) mutable {
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start).count();
    const double fraction = p.episodes_total > 0 ? static_cast<double>(p.episodes_done) / p.episodes_total : 1.0;
    const double rate = elapsed > 0.0 ? p.episodes_done / elapsed : 0.0;
    const double left = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    char text[160];
    std::snprintf(text, sizeof text, "%3.0f%%  runs %d/%d  %.0f episodes/s  %s left", 100.0 * fraction, p.runs_done,
                  p.runs_total, rate, clock_text(left).c_str());
    if (terminal) {
      const int width = 30;
      const int filled = static_cast<int>(fraction * width);
      std::fprintf(stderr, "\r[%s%s] %s  ", std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), text);
      if (p.episodes_done >= p.episodes_total) std::fprintf(stderr, "\n");
    } else if (now - last_line >= std::chrono::seconds(10) || p.episodes_done >= p.episodes_total) {
      last_line = now;
      std::fprintf(stderr, "cfq run: %s\n", text);
    }
  };
}

int run(const RunOptions& options) {
  std::vector<std::string> overrides = options.scenario.overrides;
  if (options.runs > 0) overrides.push_back("experiment.runs=" + std::to_string(options.runs));
  if (options.episodes > 0) overrides.push_back("experiment.episodes=" + std::to_string(options.episodes));
  if (options.no_plots) overrides.push_back("output.plots=false");
  const std::vector<scenario::Scenario> variants = scenario::load_scenarios(options.scenario.file, overrides);
  const std::filesystem::path out = options.out.empty() ? variants.front().output.dir : options.out;

  experiment::RunnerOptions runner;
  runner.out = out;
  runner.threads = options.threads;
  runner.resume = options.resume;
  runner.stop = &stop_requested;
  if (!options.quiet) runner.on_progress = progress_reporter();
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const experiment::ExperimentResult result = experiment::run_experiment(variants, runner);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  if (!result.complete) {
    std::cerr << "cfq run: stopped; every completed run is kept in " << (out / "runs").string()
              << "; continue with --resume\n";
    return 130;
  }
  experiment::write_outputs(result, out);
  std::cout << experiment::summary_table(result) << "\nwrote " << (out / "curves.csv").string() << ", "
            << (out / "summary.json").string() << ", " << (out / "config.yaml").string() << "\n";
  std::cout.flush();  // before the plot script writes to the same stream
  if (variants.front().output.plots) draw_plots(out, options.quiet);
  return 0;
}

}  // namespace

Subcommand add_run(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command = app.add_subcommand("run", "Learn: every variant x run of a scenario, with curves and figures");
  add_scenario_options(*command, options->scenario);
  command->add_option("--runs", options->runs, "runs per variant (experiment.runs)")->check(CLI::PositiveNumber);
  command->add_option("--episodes", options->episodes, "episodes per run (experiment.episodes)")
      ->check(CLI::PositiveNumber);
  command->add_option("--threads", options->threads, "threads (0: experiment.threads; there 0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--out", options->out, "output directory (output.dir)");
  command->add_flag("--resume", options->resume, "keep the completed runs already in the output directory");
  command->add_flag("--no-plots", options->no_plots, "do not draw the figures");
  command->add_flag("--quiet", options->quiet, "no progress on stderr");
  return {command, [options] { return run(*options); }};
}

}  // namespace cfq::cli
