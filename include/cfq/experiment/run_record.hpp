// One completed run of a variant, as kept on disk so that an interrupted experiment can resume: the learning
// curve in blocks of episodes and the final window. Text with 17 significant digits, so a record reads back
// to the same doubles and the curves written from it are the same bytes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cfq::experiment {

// Means over a set of episodes.
struct EpisodeMeans {
  long long episodes = 0;
  double steps = 0.0;
  double time = 0.0;
  double reward = 0.0;
  double collisions = 0.0;
};

struct BlockMeans {
  long long end_episode = 0;  // 1-based episode that closes the block
  EpisodeMeans means;
};

struct RunRecord {
  std::vector<BlockMeans> blocks;
  EpisodeMeans final_window;
  long long decisions = 0;
};

// Accumulates episodes into blocks and the final window.
class RunRecorder {
 public:
  RunRecorder(long long episodes, int block, int final_window);
  void add(long long steps, double time, double reward, long long collisions);
  [[nodiscard]] RunRecord finish();

 private:
  struct Sums {
    long long episodes = 0;
    double steps = 0.0, time = 0.0, reward = 0.0, collisions = 0.0;
    void add(long long s, double t, double r, long long c);
    [[nodiscard]] EpisodeMeans means() const;
  };
  long long episodes_;
  int block_;
  long long final_start_;
  long long seen_ = 0;
  Sums block_sums_;
  Sums final_sums_;
  RunRecord record_;
};

void save_record(const RunRecord& record, std::uint64_t fingerprint, const std::filesystem::path& file);
// The record, or nothing when the file does not exist. Throws std::runtime_error when it is malformed or its
// fingerprint differs (it belongs to another configuration).
[[nodiscard]] std::optional<RunRecord> load_record(std::uint64_t fingerprint,
                                                   const std::filesystem::path& file);

}  // namespace cfq::experiment
