// The table of a sweep (the `sweep:` key): one row per point with its coordinates, its final performance and
// how fast it got there; sweep.csv in the output folder, and the table `cfq run` prints after its summary.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "cfq/experiment/runner.hpp"

namespace cfq::experiment {

// True when some variant of the result is a point of a sweep.
[[nodiscard]] bool has_sweep(const ExperimentResult& result);

// The end of the first block whose mean steps over the runs are at most `factor` times the optimum; empty
// when no optimum is known or no block gets there.
[[nodiscard]] std::optional<long long> episodes_to_reach(const VariantResult& variant, double factor);

// sweep.csv: variant, one column per swept key, runs, final_steps, final_steps_stderr, collisions,
// collisions_stderr, optimal_steps, episodes_to_1_5x_optimum (empty where unknown). Written atomically.
void write_sweep_table(const ExperimentResult& result, const std::filesystem::path& out);

// The same as a table for the terminal.
[[nodiscard]] std::string sweep_table(const ExperimentResult& result);

}  // namespace cfq::experiment
