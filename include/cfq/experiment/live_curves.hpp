// The learning curves of a run under way: OUT/curves.live.csv, in curves.csv's columns, the blocks done so
// far of every run (those on disk and those being computed), rewritten whole (atomically) as blocks complete,
// at most every few seconds, and removed once the final curves.csv is written. What `cfq report` and plot.py
// draw of an unfinished run, and where the progress line's latest block comes from (docs/results.md).
#pragma once

#include <chrono>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "cfq/experiment/plan.hpp"
#include "cfq/experiment/run_record.hpp"

namespace cfq::experiment {

inline constexpr const char* live_curves_file = "curves.live.csv";

// curves.csv's header and one line of it (a block of a run of a variant), shared with write_outputs.
[[nodiscard]] std::string curves_header();
[[nodiscard]] std::string curves_line(const std::string& variant, int run, const BlockMeans& block);

class LiveCurves {
 public:
  // The plan's variants and the blocks of the runs it found on disk; written to `out`/curves.live.csv.
  LiveCurves(const Plan& plan, std::filesystem::path out, std::chrono::milliseconds every);

  // A block of a run just completed (from any thread): kept, and the file rewritten when `every` has passed.
  void block(int variant, int run, const BlockMeans& block);
  // The file now (a run's end).
  void write();
  // The latest block: the variant's name, the block's last episode and its mean (time where it is
  // continuous, else steps) over the run.
  struct Latest {
    std::string variant;
    long long end_episode = 0;
    double mean = 0.0;
    bool timed = false;
  };
  [[nodiscard]] std::optional<Latest> latest() const;

 private:
  void write_locked();

  std::filesystem::path file_;
  std::chrono::milliseconds every_;
  std::vector<std::string> names_;
  std::vector<char> timed_;
  std::vector<std::vector<std::vector<BlockMeans>>> blocks_;  // [variant][run]
  std::optional<Latest> latest_;
  std::chrono::steady_clock::time_point last_write_;
  mutable std::mutex mutex_;
};

}  // namespace cfq::experiment
