// One Best-Q reference run as kept on disk (in OUT/best-q/KEY or the cache), so that a resumed or another
// experiment with the same environment and learning settings reuses it: the run's mean steps per episode.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace cfq::experiment {

// One line: `cfq-best-q 2 KEY RUN MEAN_STEPS CHECKSUM`, the checksum FNV-1a of the text before it.
void save_best_q_record(double mean_steps, std::uint64_t key, int run, const std::filesystem::path& file);

// What load_best_q_record found: the mean; or nothing when there is no file; or, when the file cannot be used
// (unreadable, another version, its checksum fails, another run's, not a positive finite mean), nothing and
// the problem, so that the run is reported and redone.
struct LoadedBestQ {
  std::optional<double> mean_steps;
  std::string problem;
};

// Throws std::runtime_error when the record's key differs: it belongs to another configuration.
[[nodiscard]] LoadedBestQ load_best_q_record(std::uint64_t key, int run, const std::filesystem::path& file);

}  // namespace cfq::experiment
