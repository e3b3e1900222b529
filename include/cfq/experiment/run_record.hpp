// One completed run of a variant, as kept on disk so that an interrupted experiment can resume: the learning
// curve in blocks of episodes and the final window. Text with 17 significant digits, so a record reads back
// to the same doubles and the curves written from it are the same bytes.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cfq/world/episode_outcome.hpp"

namespace cfq::experiment {

// Means over a set of episodes. The navigation measures of world/episode_outcome.hpp (docs/results.md) are
// means of per-episode values: shares for collided, success and stuck, in [0, 1] for SPL and SCT.
struct EpisodeMeans {
  long long episodes = 0;
  double steps = 0.0;
  double time = 0.0;
  double reward = 0.0;
  double collisions = 0.0;    // decisions touching a wall
  double restarts = 0.0;      // resets to a start by a reset_to_start patch
  double reached_goal = 0.0;  // the share of the episodes that reached the goal (the others hit the step cap)
  double contacts = 0.0;      // contacts that began
  double contact_time = 0.0;  // time touching a wall
  double collided = 0.0;      // the share with any contact
  double success = 0.0;       // the share that reached the goal without any contact
  double spl = 0.0;
  double sct = 0.0;
  double path_length = 0.0;  // m
  double stuck = 0.0;        // the share found stuck (experiment.stuck_time)
};

// Every mean of EpisodeMeans once, in the order of the record files: its key in summary.json and curves.csv,
// and what it may hold.
enum class MeanKind { steps, count, share, any };
struct MeanField {
  std::string_view key;
  double EpisodeMeans::*member;
  MeanKind kind;
};
inline constexpr std::array<MeanField, 14> mean_fields{{
    {"mean_steps", &EpisodeMeans::steps, MeanKind::steps},
    {"mean_time_s", &EpisodeMeans::time, MeanKind::count},
    {"mean_return", &EpisodeMeans::reward, MeanKind::any},
    {"collisions", &EpisodeMeans::collisions, MeanKind::count},
    {"restarts", &EpisodeMeans::restarts, MeanKind::count},
    {"reached_goal", &EpisodeMeans::reached_goal, MeanKind::share},
    {"contacts", &EpisodeMeans::contacts, MeanKind::count},
    {"contact_time", &EpisodeMeans::contact_time, MeanKind::count},
    {"collided", &EpisodeMeans::collided, MeanKind::share},
    {"success", &EpisodeMeans::success, MeanKind::share},
    {"spl", &EpisodeMeans::spl, MeanKind::share},
    {"sct", &EpisodeMeans::sct, MeanKind::share},
    {"path_length_m", &EpisodeMeans::path_length, MeanKind::count},
    {"stuck", &EpisodeMeans::stuck, MeanKind::share},
}};

// One episode's values as means over one episode.
[[nodiscard]] EpisodeMeans means_of(const world::EpisodeOutcome& episode);

struct BlockMeans {
  long long end_episode = 0;  // 1-based episode that closes the block
  EpisodeMeans means;
};

// One episode of a run, for episodes.csv (output.episodes): the environment's account of it.
using EpisodeRow = world::EpisodeOutcome;

// The columns of episodes.csv, and a run's episodes as its lines after the header.
inline constexpr std::string_view episode_columns =
    "variant,run,episode,steps,time_s,return,collisions,restarts,reached_goal,contacts,contact_time,collided,"
    "success,path_length_m,reference_length_m,reference_time,spl,sct,truncated,start_x,start_y,stuck,stuck_x,"
    "stuck_y,stuck_at,stuck_mode";
[[nodiscard]] std::string episode_lines(const std::vector<EpisodeRow>& rows, const std::string& variant_field,
                                        int run);

struct RunRecord {
  std::vector<BlockMeans> blocks;
  EpisodeMeans final_window;
  EpisodeMeans evaluation;  // experiment.evaluation's greedy episodes after learning (episodes 0: none)
  long long decisions = 0;  // of the learning episodes
};

// Accumulates episodes into blocks and the final window.
class RunRecorder {
 public:
  RunRecorder(long long episodes, int block, int final_window);
  void add(const world::EpisodeOutcome& episode);
  [[nodiscard]] RunRecord finish();
  // The blocks complete so far.
  [[nodiscard]] const std::vector<BlockMeans>& blocks() const { return record_.blocks; }

 private:
  // Sums of the means' values (EpisodeMeans holding sums until divided by its episodes).
  struct Sums {
    EpisodeMeans sums;
    void add(const EpisodeMeans& episode);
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

// The record as the text of its file (below), and written atomically to `file`.
[[nodiscard]] std::string record_text(const RunRecord& record, std::uint64_t fingerprint, int run);
void save_record(const RunRecord& record, std::uint64_t fingerprint, int run,
                 const std::filesystem::path& file);
// The largest run record read (64 MiB: a million blocks).
inline constexpr long long max_record_bytes = 64LL * 1024 * 1024;

// What load_record found: the record; or nothing when the file does not exist; or, when it exists but cannot
// be used (unreadable, truncated, its checksum fails, its counts do not fit), nothing and the problem, so
// that the run is reported and redone.
struct LoadedRecord {
  std::optional<RunRecord> record;
  std::string problem;
};

// What a run of the experiment must have recorded: a record is checked against it, so that a record whose
// checksum holds but whose content is not of this experiment (blocks removed and the checksum recomputed, a
// value out of range) is redone rather than read past its end or averaged into the results.
struct RecordShape {
  long long episodes = 0;
  int block = 1;
  int final_window = 0;
  long long max_steps = 0;  // the step cap of one episode
  int evaluation = 0;       // greedy episodes after learning
};
[[nodiscard]] RecordShape record_shape(long long episodes, int block, int final_window, long long max_steps,
                                       int evaluation = 0);

// The problem with `record` for an experiment of `shape`, empty when there is none: the block count and
// each block's episodes, the final window's episodes, every mean finite and in its range (steps within the
// cap, shares within [0, 1], counts not negative), and the decisions equal to the steps the blocks add up to.
[[nodiscard]] std::string shape_problem(const RunRecord& record, const RecordShape& shape);

// The checksum of a record's header line: over every field after the version (fingerprint, run, decision
// and block counts) and the body.
[[nodiscard]] std::uint64_t record_checksum(std::uint64_t fingerprint, int run, long long decisions,
                                            std::size_t blocks, std::string_view body);

// Records are text: a header `cfq-run 6 FINGERPRINT RUN DECISIONS BLOCKS CHECKSUM` (FNV-1a of every field
// after the version and the body), then one line per block, the final window and, with experiment.evaluation,
// the line `evaluation MEANS` of the greedy episodes. A record of another run
// index (files swapped or copied) or not of the shape is unusable. Throws std::runtime_error when the
// fingerprint differs (the record belongs to another configuration: refused, never overwritten silently).
[[nodiscard]] LoadedRecord load_record(std::uint64_t fingerprint, int run, const RecordShape& shape,
                                       const std::filesystem::path& file);
// The same from the record's text (as record_text made it; also how MPI ranks send their runs); throws
// std::runtime_error("written with another configuration") on a foreign fingerprint.
[[nodiscard]] LoadedRecord parse_record(std::uint64_t fingerprint, int run, const RecordShape& shape,
                                        const std::string& text);

}  // namespace cfq::experiment
