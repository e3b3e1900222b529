// The files of an output directory (docs/reproduction.md lists them): curves.csv, summary.json, config.yaml,
// the per-variant maps, and the table printed at the end of `cfq run`.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cfq/discretisation/macro_states.hpp"
#include "cfq/experiment/runner.hpp"
#include "cfq/learning/q_table.hpp"
#include "cfq/world/layout.hpp"

namespace cfq::experiment {

// A CSV field: quoted when it holds a comma, a quote or a line break (a sweep point's name holds commas).
[[nodiscard]] std::string csv_field(const std::string& text);
// A number as the output files write it: 10 significant digits (curves.csv, the table's optimum).
[[nodiscard]] std::string number_field(double v);

// episodes.csv (output.episodes): variant, run, episode, steps, time_s, return, collisions, reached_goal,
// from the runs' episode files, written atomically.
void write_episodes(const ExperimentResult& result, const std::filesystem::path& out);

// The mean of values and its standard error (0 for fewer than two values).
struct MeanError {
  double mean = 0.0;
  double error = 0.0;
};
[[nodiscard]] MeanError mean_and_error(const std::vector<double>& values);
// The same over a variant's runs, of one quantity of its final window.
[[nodiscard]] MeanError final_mean(const VariantResult& variant, double EpisodeMeans::*member);
// The same of its greedy evaluation after learning (experiment.evaluation; zeros without one).
[[nodiscard]] MeanError evaluation_mean(const VariantResult& variant, double EpisodeMeans::*member);

// Greedy episodes of each variant's first run written to traces/VARIANT.csv.
inline constexpr int sample_trajectories = 5;

// maps/VARIANT.csv: col, row, x, y, free, goal, patch, macro_state, greedy_action (of the learnt table; -1
// where all its actions are equal, i.e. never learnt). `on_cells`: the table is over S (Q-learning), else
// over M.
void write_cell_map(const world::Layout& layout, const discretisation::MacroStates& macro_states,
                    const learning::QTable& q, bool on_cells, const std::filesystem::path& file);

// curves.csv (tidy: variant, run, block_end_episode, mean_steps, mean_time_s, mean_return, collisions) and
// summary.json, atomically; config.yaml, the effective scenario with every default.
void write_outputs(const ExperimentResult& result, const std::filesystem::path& out);

// A share as the tables print it: "100%" only when it is all, else to 0.1 %, rounded down.
[[nodiscard]] std::string share_text(double share);

// The table `cfq run` prints: per variant the final means over the last final_window episodes, with standard
// errors.
[[nodiscard]] std::string summary_table(const ExperimentResult& result);

}  // namespace cfq::experiment
