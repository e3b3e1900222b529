// The slippery-versus-normal study: the same learners (and the planner) on several grounds, side by side.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cfq/experiment/runner.hpp"

namespace cfq::experiment {

struct GroundResult {
  std::string ground;  // the scenario's name
  std::filesystem::path out;
  ExperimentResult result;
};

// Writes (atomically) DIR/compare.csv: ground, variant, algorithm, then the final window's mean_time_s,
// mean_time_s_stderr, collisions, collisions_stderr, mean_steps and mean_steps_stderr over runs; and
// DIR/compare.md, the same as a Markdown table.
void write_comparison(const std::vector<GroundResult>& grounds, const std::filesystem::path& dir);

}  // namespace cfq::experiment
