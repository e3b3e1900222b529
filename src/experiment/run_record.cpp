#include "cfq/experiment/run_record.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "cfq/core/atomic_file.hpp"

namespace cfq::experiment {

void RunRecorder::Sums::add(long long s, double t, double r, long long c) {
  ++episodes;
  steps += static_cast<double>(s);
  time += t;
  reward += r;
  collisions += static_cast<double>(c);
}

EpisodeMeans RunRecorder::Sums::means() const {
  const double n = episodes > 0 ? static_cast<double>(episodes) : 1.0;
  return {episodes, steps / n, time / n, reward / n, collisions / n};
}

RunRecorder::RunRecorder(long long episodes, int block, int final_window)
    : episodes_(episodes), block_(block), final_start_(std::max<long long>(0, episodes - final_window)) {}

void RunRecorder::add(long long steps, double time, double reward, long long collisions) {
  block_sums_.add(steps, time, reward, collisions);
  if (seen_ >= final_start_) final_sums_.add(steps, time, reward, collisions);
  record_.decisions += steps;
  ++seen_;
  if (block_sums_.episodes == block_ || seen_ == episodes_) {
    record_.blocks.push_back({seen_, block_sums_.means()});
    block_sums_ = Sums{};
  }
}

RunRecord RunRecorder::finish() {
  record_.final_window = final_sums_.means();
  return record_;
}

namespace {

void write_means(std::ostream& out, const EpisodeMeans& m) {
  out << m.episodes << ' ' << m.steps << ' ' << m.time << ' ' << m.reward << ' ' << m.collisions;
}

bool read_means(std::istream& in, EpisodeMeans& m) {
  return static_cast<bool>(in >> m.episodes >> m.steps >> m.time >> m.reward >> m.collisions);
}

}  // namespace

void save_record(const RunRecord& record, std::uint64_t fingerprint, const std::filesystem::path& file) {
  std::ostringstream out;
  out.precision(17);
  out << "cfq-run 1 " << fingerprint << ' ' << record.decisions << ' ' << record.blocks.size() << '\n';
  for (const BlockMeans& b : record.blocks) {
    out << b.end_episode << ' ';
    write_means(out, b.means);
    out << '\n';
  }
  out << "final ";
  write_means(out, record.final_window);
  out << '\n';
  core::write_file_atomically(file, out.str());
}

std::optional<RunRecord> load_record(std::uint64_t fingerprint, const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  std::string magic;
  int version = 0;
  std::uint64_t saved = 0;
  std::size_t blocks = 0;
  RunRecord record;
  in >> magic >> version >> saved >> record.decisions >> blocks;
  if (magic != "cfq-run" || version != 1)
    throw std::runtime_error("'" + file.string() + "' is not a cfq run record");
  if (saved != fingerprint) {
    throw std::runtime_error("'" + file.string() +
                             "' was written with another configuration; run without --resume to start over");
  }
  record.blocks.resize(blocks);
  for (BlockMeans& b : record.blocks) {
    if (!(in >> b.end_episode) || !read_means(in, b.means))
      throw std::runtime_error("'" + file.string() + "' is truncated");
  }
  std::string word;
  if (!(in >> word) || word != "final" || !read_means(in, record.final_window)) {
    throw std::runtime_error("'" + file.string() + "' is truncated");
  }
  return record;
}

}  // namespace cfq::experiment
