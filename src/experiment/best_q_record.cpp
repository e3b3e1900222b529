#include "cfq/experiment/best_q_record.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "cfq/core/atomic_file.hpp"
#include "cfq/core/checksum.hpp"
#include "cfq/core/read_file.hpp"

namespace cfq::experiment {

namespace {

// A record is one short line; anything much longer is no record.
constexpr long long max_best_q_bytes = 256;

std::string content(std::uint64_t key, int run, double mean_steps) {
  char text[96];
  std::snprintf(text, sizeof text, "cfq-best-q 2 %llu %d %.17g", static_cast<unsigned long long>(key), run,
                mean_steps);
  return text;
}

}  // namespace

void save_best_q_record(double mean_steps, std::uint64_t key, int run, const std::filesystem::path& file) {
  const std::string text = content(key, run, mean_steps);
  core::write_file_atomically(file, text + ' ' + std::to_string(core::fnv1a(text)) + '\n');
}

LoadedBestQ load_best_q_record(std::uint64_t key, int run, const std::filesystem::path& file) {
  LoadedBestQ loaded;
  const std::optional<std::string> bytes = core::read_record_file(file, max_best_q_bytes, loaded.problem);
  if (!bytes) return loaded;
  std::istringstream in(*bytes);
  std::string magic;
  int version = 0;
  std::uint64_t saved_key = 0;
  int saved_run = -1;
  double mean_steps = 0.0;
  std::uint64_t checksum = 0;
  in >> magic >> version >> saved_key >> saved_run >> mean_steps >> checksum;
  if (!in || magic != "cfq-best-q" || version != 2) {
    loaded.problem = "not a cfq Best-Q record (version 2)";
    return loaded;
  }
  if (saved_key != key) {
    throw std::runtime_error("'" + file.string() +
                             "' was written with another configuration; start over with --force (it replaces "
                             "the results in that folder)");
  }
  if (core::fnv1a(content(saved_key, saved_run, mean_steps)) != checksum) {
    loaded.problem = "its content does not match its checksum (edited or corrupt)";
    return loaded;
  }
  if (saved_run != run) {
    loaded.problem =
        "it is the record of run " + std::to_string(saved_run) + ", not of run " + std::to_string(run);
    return loaded;
  }
  if (!std::isfinite(mean_steps) || mean_steps <= 0.0) {
    loaded.problem = "its mean is not a positive number";
    return loaded;
  }
  loaded.mean_steps = mean_steps;
  return loaded;
}

}  // namespace cfq::experiment
