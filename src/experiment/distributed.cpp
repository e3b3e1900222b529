#include "cfq/experiment/distributed.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "cfq/core/atomic_file.hpp"
#include "cfq/experiment/execute.hpp"
#include "cfq/experiment/plan.hpp"

namespace cfq::experiment {

namespace {

// Every rank learns whether any failed; the failed ones rethrow their own error, the others RankFailure, so
// that no rank waits at the next collective call for a rank that is gone.
void agree(const std::exception_ptr& failure) {
  int mine = failure ? 1 : 0;
  int total = 0;
  MPI_Allreduce(&mine, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  if (failure) std::rethrow_exception(failure);
  if (total > 0) throw RankFailure(total);
}

template <typename F>
std::exception_ptr attempt(F&& f) {
  try {
    f();
  } catch (...) {
    return std::current_exception();
  }
  return nullptr;
}

// One rank's finished jobs as text: per job a line `JOB SECONDS BYTES`, then BYTES of payload (the run's
// record as its file has it, or a Best-Q run's mean), so that the doubles arrive exactly.
std::string pack(const Plan& plan, const std::vector<JobOutcome>& outcomes) {
  std::string out;
  for (std::size_t j = 0; j < outcomes.size(); ++j) {
    if (!outcomes[j].done) continue;
    const Job& job = plan.jobs[j];
    std::string payload;
    if (job.reference >= 0) {
      char text[32];
      std::snprintf(text, sizeof text, "%.17g", outcomes[j].best_q_mean_steps);
      payload = text;
    } else {
      payload = record_text(outcomes[j].record, plan.spaces[job.variant].fingerprint, job.run);
    }
    char header[96];
    std::snprintf(header, sizeof header, "%zu %.17g %zu\n", j, outcomes[j].seconds, payload.size());
    out += header;
    out += payload;
  }
  return out;
}

void unpack(const Plan& plan, const std::string& text, std::vector<JobOutcome>& outcomes) {
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t line_end = text.find('\n', at);
    std::istringstream header(text.substr(at, line_end - at));
    std::size_t j = 0, bytes = 0;
    double seconds = 0.0;
    header >> j >> seconds >> bytes;
    if (!header || j >= outcomes.size() || line_end == std::string::npos ||
        line_end + 1 + bytes > text.size())
      throw std::logic_error("a rank sent a malformed outcome");
    const std::string payload = text.substr(line_end + 1, bytes);
    at = line_end + 1 + bytes;
    const Job& job = plan.jobs[j];
    JobOutcome& outcome = outcomes[j];
    outcome.seconds = seconds;
    if (job.reference >= 0) {
      outcome.best_q_mean_steps = std::strtod(payload.c_str(), nullptr);
    } else {
      LoadedRecord loaded = parse_record(plan.spaces[job.variant].fingerprint, job.run,
                                         record_shape_of(plan.variants[job.variant]), payload);
      if (!loaded.record) throw std::logic_error("a rank sent an unusable record: " + loaded.problem);
      outcome.record = std::move(*loaded.record);
    }
    outcome.done = true;
  }
}

// Rank 0 gathers every rank's packed outcomes.
std::vector<std::string> gather(const std::string& mine, const MpiSession& session) {
  long long size = static_cast<long long>(mine.size());
  std::vector<long long> sizes(static_cast<std::size_t>(session.size()));
  MPI_Gather(&size, 1, MPI_LONG_LONG, sizes.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  std::vector<int> counts(sizes.size()), offsets(sizes.size());
  long long total = 0;
  for (std::size_t r = 0; r < sizes.size(); ++r) {
    counts[r] = static_cast<int>(sizes[r]);
    offsets[r] = static_cast<int>(total);
    total += sizes[r];
  }
  std::string all(session.writer() ? static_cast<std::size_t>(total) : 0, '\0');
  MPI_Gatherv(mine.data(), static_cast<int>(mine.size()), MPI_CHAR, all.data(), counts.data(), offsets.data(),
              MPI_CHAR, 0, MPI_COMM_WORLD);
  std::vector<std::string> parts;
  if (!session.writer()) return parts;
  for (std::size_t r = 0; r < sizes.size(); ++r)
    parts.push_back(all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(counts[r])));
  return parts;
}

// A rank's progress counts its own jobs against its own share.
void own_share(Plan& plan, const MpiSession& session) {
  for (std::size_t j = 0; j < plan.jobs.size(); ++j) {
    if (static_cast<int>(j % static_cast<std::size_t>(session.size())) == session.rank()) continue;
    const Job& job = plan.jobs[j];
    const scenario::Scenario& variant = plan.variants[job.variant];
    plan.progress.runs_total -= 1;
    plan.progress.episodes_total -= job.reference >= 0
                                        ? variant.experiment.reference.best_q->episodes +
                                              variant.experiment.reference.best_q->eval_episodes
                                        : variant.experiment.episodes;
  }
}

// Progress over every rank's jobs: each rank but the writer leaves what it has done of its share in a small
// file of the output folder (written atomically a few times a second; the folder is shared, as the runs'
// records are), and the writer adds those to its own, so that its line counts every job. Progress is only
// shown: a file that cannot be written or read counts as nothing done.
std::filesystem::path progress_file(const std::filesystem::path& out, int rank) {
  return out / (".progress-rank-" + std::to_string(rank));
}

std::function<void(const Progress&)> progress_writer(const std::filesystem::path& out, int rank,
                                                     const Progress& start) {
  return [file = progress_file(out, rank), start](const Progress& p) {
    try {
      core::write_file_atomically(file, std::to_string(p.episodes_done - start.episodes_done) + " " +
                                            std::to_string(p.runs_done - start.runs_done) + "\n");
    } catch (const std::exception&) {
    }
  };
}

using ProgressReporter = std::shared_ptr<const std::function<void(const Progress&)>>;

std::function<void(const Progress&)> progress_of_all(const std::filesystem::path& out,
                                                     ProgressReporter report, const Progress& all,
                                                     int ranks) {
  return [out, report = std::move(report), all, ranks](const Progress& own) {
    Progress sum = all;
    sum.episodes_done = own.episodes_done;
    sum.runs_done = own.runs_done;
    for (int rank = 1; rank < ranks; ++rank) {
      std::ifstream in(progress_file(out, rank));
      long long episodes = 0;
      int runs = 0;
      if (in >> episodes >> runs) {
        sum.episodes_done += episodes;
        sum.runs_done += runs;
      }
    }
    (*report)(sum);
  };
}

void remove_progress_files(const std::filesystem::path& out, int ranks) {
  std::error_code ignored;
  for (int rank = 1; rank < ranks; ++rank) std::filesystem::remove(progress_file(out, rank), ignored);
}

}  // namespace

bool MpiSession::launched_by_mpi() {
  // Open MPI's mpirun, MPICH's and Intel's mpiexec (PMI), and SLURM's srun set these in every rank.
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);  // only the main thread calls MPI
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  MPI_Finalize();
}

ExperimentResult run_experiment_distributed(const std::vector<scenario::Scenario>& variants,
                                            const RunnerOptions& options, const MpiSession& session) {
  const auto started = std::chrono::steady_clock::now();
  // Plan: the writer prepares the folders first; then the others read what is on disk, the same as it saw.
  std::optional<Plan> plan;
  if (session.writer()) agree(attempt([&] { plan = plan_experiment(variants, options, PlanRole::writer); }));
  if (!session.writer()) agree(nullptr);
  RunnerOptions rank_options = options;
  if (!session.writer()) {
    rank_options.on_progress = nullptr;
    rank_options.on_warning = nullptr;
    agree(attempt([&] { plan = plan_experiment(variants, rank_options, PlanRole::reader); }));
  } else {
    agree(nullptr);
  }
  const Progress all = plan->progress;  // every rank's jobs
  own_share(*plan, session);
  // One reporter for the lines during the run and the last one (it prints the end once).
  const ProgressReporter report =
      options.on_progress ? std::make_shared<const std::function<void(const Progress&)>>(options.on_progress)
                          : nullptr;
  if (session.writer() && report) {
    remove_progress_files(options.out, session.size());  // a killed job's, before the others write theirs
    rank_options.on_progress = progress_of_all(options.out, report, all, session.size());
  }
  agree(nullptr);  // the stale files are gone before any rank reports
  // Every rank is started with the same options: a progress file only when the writer shows progress.
  if (!session.writer() && report)
    rank_options.on_progress = progress_writer(options.out, session.rank(), plan->progress);
  plan->result.plan_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  // Execute this rank's share; persist as each job ends.
  std::vector<JobOutcome> outcomes;
  const auto rank = static_cast<std::size_t>(session.rank());
  const auto size = static_cast<std::size_t>(session.size());
  agree(attempt([&] {
    outcomes = execute_jobs(*plan, rank_options, [&](std::size_t j) { return j % size == rank; });
  }));
  // Rank 0 gathers and assembles.
  const std::vector<std::string> parts = gather(pack(*plan, outcomes), session);
  for (std::size_t r = 1; r < parts.size(); ++r) unpack(*plan, parts[r], outcomes);
  ExperimentResult result =
      assemble(std::move(*plan), outcomes,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  if (session.writer()) {
    remove_progress_files(options.out, session.size());
    if (result.complete && report) {  // the last line, once every rank's jobs are in
      Progress last = all;
      last.episodes_done = all.episodes_total;
      last.runs_done = all.runs_total;
      (*report)(last);
    }
  }
  return result;
}

}  // namespace cfq::experiment
