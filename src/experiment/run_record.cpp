#include "cfq/experiment/run_record.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "cfq/core/atomic_file.hpp"
#include "cfq/core/checksum.hpp"
#include "cfq/core/read_file.hpp"

namespace cfq::experiment {

void RunRecorder::Sums::add(long long s, double t, double r, long long c, long long k, bool goal) {
  ++episodes;
  steps += static_cast<double>(s);
  time += t;
  reward += r;
  collisions += static_cast<double>(c);
  restarts += static_cast<double>(k);
  reached += goal ? 1.0 : 0.0;
}

EpisodeMeans RunRecorder::Sums::means() const {
  const double n = episodes > 0 ? static_cast<double>(episodes) : 1.0;
  return {episodes, steps / n, time / n, reward / n, collisions / n, restarts / n, reached / n};
}

RunRecorder::RunRecorder(long long episodes, int block, int final_window)
    : episodes_(episodes), block_(block), final_start_(std::max<long long>(0, episodes - final_window)) {}

void RunRecorder::add(long long steps, double time, double reward, long long collisions, long long restarts,
                      bool reached_goal) {
  block_sums_.add(steps, time, reward, collisions, restarts, reached_goal);
  if (seen_ >= final_start_) final_sums_.add(steps, time, reward, collisions, restarts, reached_goal);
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
  out << m.episodes << ' ' << m.steps << ' ' << m.time << ' ' << m.reward << ' ' << m.collisions << ' '
      << m.restarts << ' ' << m.reached_goal;
}

bool read_means(std::istream& in, EpisodeMeans& m) {
  return static_cast<bool>(in >> m.episodes >> m.steps >> m.time >> m.reward >> m.collisions >> m.restarts >>
                           m.reached_goal);
}

}  // namespace

std::string record_text(const RunRecord& record, std::uint64_t fingerprint, int run) {
  std::ostringstream body;
  body.precision(17);
  for (const BlockMeans& b : record.blocks) {
    body << b.end_episode << ' ';
    write_means(body, b.means);
    body << '\n';
  }
  body << "final ";
  write_means(body, record.final_window);
  body << '\n';
  const std::string text = body.str();
  std::ostringstream out;
  out << "cfq-run 4 " << fingerprint << ' ' << run << ' ' << record.decisions << ' ' << record.blocks.size()
      << ' ' << core::fnv1a(text) << '\n'
      << text;
  return out.str();
}

void save_record(const RunRecord& record, std::uint64_t fingerprint, int run,
                 const std::filesystem::path& file) {
  core::write_file_atomically(file, record_text(record, fingerprint, run));
}

LoadedRecord load_record(std::uint64_t fingerprint, int run, const std::filesystem::path& file) {
  LoadedRecord loaded;
  const std::optional<std::string> bytes = core::read_record_file(file, max_record_bytes, loaded.problem);
  if (!bytes) return loaded;
  try {
    return parse_record(fingerprint, run, *bytes);
  } catch (const std::runtime_error&) {
    throw std::runtime_error("'" + file.string() +
                             "' was written with another configuration; run without --resume to start over");
  }
}

LoadedRecord parse_record(std::uint64_t fingerprint, int run, const std::string& bytes) {
  LoadedRecord loaded;
  const std::size_t header_end = bytes.find('\n');
  std::istringstream header(bytes.substr(0, header_end));
  std::string magic;
  int version = 0;
  std::uint64_t saved = 0;
  int saved_run = -1;
  long long decisions = 0;
  long long blocks = 0;
  std::uint64_t checksum = 0;
  header >> magic >> version >> saved >> saved_run >> decisions >> blocks >> checksum;
  if (!header || magic != "cfq-run" || version != 4 || header_end == std::string::npos) {
    loaded.problem = "not a cfq run record (version 4)";
    return loaded;
  }
  // A foreign record is the user's to keep or remove: refused, not redone.
  if (saved != fingerprint) throw std::runtime_error("written with another configuration");
  if (saved_run != run) {
    loaded.problem =
        "it is the record of run " + std::to_string(saved_run) + ", not of run " + std::to_string(run);
    return loaded;
  }
  const std::string body = bytes.substr(header_end + 1);
  if (core::fnv1a(body) != checksum) {
    loaded.problem = "its content does not match its checksum (edited or corrupt)";
    return loaded;
  }
  // Each block takes at least a dozen bytes: a count beyond that is no count of this file.
  if (blocks < 0 || static_cast<std::size_t>(blocks) > body.size() / 12 + 1 || decisions < 0) {
    loaded.problem = "its block count does not fit its size";
    return loaded;
  }
  RunRecord record;
  record.decisions = decisions;
  record.blocks.resize(static_cast<std::size_t>(blocks));
  std::istringstream in(body);
  for (BlockMeans& b : record.blocks) {
    if (!(in >> b.end_episode) || !read_means(in, b.means)) {
      loaded.problem = "it is truncated";
      return loaded;
    }
  }
  std::string word;
  if (!(in >> word) || word != "final" || !read_means(in, record.final_window)) {
    loaded.problem = "it is truncated";
    return loaded;
  }
  loaded.record = std::move(record);
  return loaded;
}

std::string episode_lines(const std::vector<EpisodeRow>& rows, const std::string& variant_field, int run) {
  // variant_field is already a CSV field (experiment::csv_field).
  std::ostringstream out;
  out.precision(17);
  for (std::size_t e = 0; e < rows.size(); ++e) {
    const EpisodeRow& r = rows[e];
    out << variant_field << ',' << run << ',' << e << ',' << r.steps << ',' << r.time << ',' << r.reward
        << ',' << r.collisions << ',' << r.restarts << ',' << (r.reached_goal ? 1 : 0) << '\n';
  }
  return out.str();
}

}  // namespace cfq::experiment
