// cfq report RESULTS_DIR: one self-contained HTML page of an output directory of cfq run (tools/cfq/report.py),
// and cfq replay RESULTS_DIR VARIANT --out FILE.gif|.mp4: a variant's greedy episodes as a video
// (tools/cfq/replay.py). Both read only what the run wrote.
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "plots.hpp"

namespace cfq::cli {

namespace {

// No Python with matplotlib: nothing can be drawn, which the environment, not the input, must mend.
constexpr int exit_no_python = 3;

int script_exit(int status) {
  return status == -1 ? exit_no_python : status;
}

struct ReportOptions {
  std::string dir;
  std::string out;
};

int report(const ReportOptions& options) {
  std::vector<std::string> arguments{options.dir};
  if (!options.out.empty()) arguments.insert(arguments.end(), {"--out", options.out});
  return script_exit(run_python_script("report.py", arguments));
}

struct ReplayOptions {
  std::string dir;
  std::string variant;
  std::string out = "replay.gif";
  int episodes = 1;
  int fps = 10;
  double seconds = 8.0;
};

int replay(const ReplayOptions& options) {
  return script_exit(run_python_script(
      "replay.py",
      {options.dir, options.variant, "--out", options.out, "--episodes", std::to_string(options.episodes),
       "--fps", std::to_string(options.fps), "--seconds", std::to_string(options.seconds)}));
}

}  // namespace

Subcommand add_report(CLI::App& app) {
  auto options = std::make_shared<ReportOptions>();
  CLI::App* command =
      app.add_subcommand("report", "Write one HTML page of a run's results (cfq run writes it too)");
  command->add_option("results", options->dir, "output directory of cfq run")->required();
  command->add_option("--out", options->out, "the page (default RESULTS/report.html)");
  return {command, [options](const Context&) { return report(*options); }};
}

Subcommand add_replay(CLI::App& app) {
  auto options = std::make_shared<ReplayOptions>();
  CLI::App* command =
      app.add_subcommand("replay", "Write a variant's greedy episodes as a video (.gif or .mp4)");
  command->add_option("results", options->dir, "output directory of cfq run")->required();
  command->add_option("variant", options->variant, "the variant's name")->required();
  command->add_option("--out", options->out, "FILE.gif (Pillow) or FILE.mp4 (ffmpeg)");
  command->add_option("--episodes", options->episodes, "greedy episodes of the first run, one after another")
      ->check(CLI::Range(1, 100));
  command->add_option("--fps", options->fps, "frames per second")->check(CLI::Range(1, 60));
  command->add_option("--seconds", options->seconds, "seconds of video per episode")
      ->check(CLI::Range(0.5, 600.0));
  return {command, [options](const Context&) { return replay(*options); }};
}

}  // namespace cfq::cli
