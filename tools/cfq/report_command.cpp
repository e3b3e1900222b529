// cfq report RESULTS_DIR: one self-contained HTML page of an output directory of cfq run
// (tools/cfq/report.py), and cfq replay RESULTS_DIR VARIANT --out FILE.gif|.mp4: a variant's greedy episodes
// as a video (tools/cfq/replay.py). Both read only what the run wrote.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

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

// The replay's options as given: their defaults and bounds are replay.py's alone (it refuses a bad value,
// exit 2).
struct ReplayOptions {
  std::string dir;
  std::string variant;
  std::vector<std::pair<std::string, std::string>> given;  // (--option, value) in the order given
};

int replay(const ReplayOptions& options) {
  std::vector<std::string> arguments{options.dir, options.variant};
  for (const auto& [name, value] : options.given) arguments.insert(arguments.end(), {name, value});
  return script_exit(run_python_script("replay.py", arguments));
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
  const std::pair<const char*, const char*> forwarded[] = {
      {"--out", "FILE.gif (Pillow) or FILE.mp4 (ffmpeg); default replay.gif"},
      {"--episodes",
       "the greedy episodes traced after learning (the first run's, traces/VARIANT.csv), one after another; "
       "not the "
       "learning episodes of cfq run --episodes (1 to 100; default 1)"},
      {"--fps", "frames per second (1 to 60; default 10)"},
      {"--seconds", "seconds of video per episode (0.5 to 600; default 8)"}};
  for (const auto& [name, help] : forwarded) {
    command->add_option_function<std::string>(
        name,
        [options, name = std::string(name)](const std::string& value) {
          options->given.emplace_back(name, value);
        },
        help);
  }
  return {command, [options](const Context&) { return replay(*options); }};
}

}  // namespace cfq::cli
