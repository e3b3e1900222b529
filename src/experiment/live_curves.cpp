#include "cfq/experiment/live_curves.hpp"

#include <sstream>

#include "cfq/core/atomic_file.hpp"
#include "cfq/experiment/outputs.hpp"

namespace cfq::experiment {

std::string curves_header() {
  std::string header = "variant,run,block_end_episode";
  for (const MeanField& f : mean_fields) {
    header += ',';
    header += f.key;
  }
  return header + "\n";
}

std::string curves_line(const std::string& variant, int run, const BlockMeans& block) {
  std::string line = csv_field(variant) + ',' + std::to_string(run) + ',' + std::to_string(block.end_episode);
  for (const MeanField& f : mean_fields) {
    line += ',';
    line += number_field(block.means.*f.member);
  }
  return line + "\n";
}

LiveCurves::LiveCurves(const Plan& plan, std::filesystem::path out, std::chrono::milliseconds every)
    : file_(std::move(out) / live_curves_file), every_(every), last_write_(std::chrono::steady_clock::now()) {
  for (std::size_t v = 0; v < plan.result.variants.size(); ++v) {
    const VariantResult& variant = plan.result.variants[v];
    names_.push_back(variant.scenario.variant);
    timed_.push_back(variant.backend_traits.continuous_time ? 1 : 0);
    blocks_.emplace_back();
    for (const RunRecord& run : variant.runs)
      blocks_.back().push_back(run.blocks);  // empty where not on disk
  }
}

void LiveCurves::block(int variant, int run, const BlockMeans& block) {
  const std::lock_guard<std::mutex> lock(mutex_);
  auto& runs = blocks_.at(static_cast<std::size_t>(variant));
  if (static_cast<std::size_t>(run) >= runs.size()) runs.resize(static_cast<std::size_t>(run) + 1);
  runs[static_cast<std::size_t>(run)].push_back(block);
  const bool timed = timed_[static_cast<std::size_t>(variant)] != 0;
  latest_ = Latest{names_[static_cast<std::size_t>(variant)], block.end_episode,
                   timed ? block.means.time : block.means.steps, timed};
  if (std::chrono::steady_clock::now() - last_write_ >= every_) write_locked();
}

void LiveCurves::write() {
  const std::lock_guard<std::mutex> lock(mutex_);
  write_locked();
}

std::optional<LiveCurves::Latest> LiveCurves::latest() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

void LiveCurves::write_locked() {
  last_write_ = std::chrono::steady_clock::now();
  std::ostringstream text;
  text << curves_header();
  for (std::size_t v = 0; v < blocks_.size(); ++v) {
    for (std::size_t r = 0; r < blocks_[v].size(); ++r) {
      for (const BlockMeans& b : blocks_[v][r]) text << curves_line(names_[v], static_cast<int>(r), b);
    }
  }
  core::write_file_atomically(file_, text.str());
}

}  // namespace cfq::experiment
