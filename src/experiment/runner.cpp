#include "cfq/experiment/runner.hpp"

#include "cfq/experiment/best_q_record.hpp"

#include "cfq/discretisation/constraints.hpp"

#include <exception>

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>

#include "cfq/core/atomic_file.hpp"
#include "cfq/experiment/best_q_record.hpp"
#include "cfq/experiment/flow_maps.hpp"
#include "cfq/experiment/outputs.hpp"
#include "cfq/experiment/recording_environment.hpp"
#include "cfq/learning/best_q.hpp"
#include "cfq/learning/flow_learning.hpp"
#include "cfq/learning/learners.hpp"
#include "cfq/learning/make_agent.hpp"
#include "cfq/learning/value_iteration.hpp"
#include "cfq/scenario/emit.hpp"
#include "cfq/scenario/referenced_files.hpp"
#include "cfq/world/box2d_world.hpp"

namespace cfq::experiment {

namespace {

using Clock = std::chrono::steady_clock;

std::string numbered(const char* prefix, int index) {
  char name[64];
  std::snprintf(name, sizeof name, "%s-%05d.txt", prefix, index);
  return name;
}

// What one variant's runs share: built once, read by every thread.
struct Shared {
  std::shared_ptr<const world::Layout> layout;
  std::shared_ptr<const discretisation::MacroStates> macro_states;
  std::shared_ptr<const learning::CompulsoryFlow> flow;
  std::uint64_t fingerprint = 0;
  std::filesystem::path runs_dir;
  std::filesystem::path cache_dir;  // output.cache/runs/FINGERPRINT, when output.cache is set
};

std::string hex(std::uint64_t key) {
  char text[20];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(key));
  return text;
}

struct Job {
  int variant;  // for a Best-Q job: the first variant of its reference
  int run;
  int reference;  // -1 for a learning run, else the index of the Best-Q reference
};

// The "Best Q-learning" runs of one environment, shared by every variant (and, through output.cache, every
// output) with the same environment, learning parameters and Best-Q settings.
struct Reference {
  std::uint64_t key = 0;
  std::filesystem::path dir;
  std::vector<double> runs;
  std::vector<int> variants;
};

// The variant's space: its layout and macro-states (cheap; built for every variant before anything is
// written).
Shared prepare_space(const scenario::Scenario& variant) {
  Shared shared;
  shared.layout = std::make_shared<const world::Layout>(variant);
  shared.macro_states = learning::make_macro_states(*shared.layout);
  return shared;
}

// Section 2.2's C1-C3 for the macro-states of a variant that learns on them: one warning per violated
// constraint, or a refusal (std::invalid_argument) when `strict`.
template <typename Warn>
void check_macro_constraints(const scenario::Scenario& variant, const Shared& shared, bool strict,
                             Warn warn) {
  if (!learning::learner(variant.learning.algorithm).traits.tables_on_macro_states) return;
  const discretisation::LevelReport m = discretisation::check_macro_level(
      shared.layout->lattice(), shared.layout->free_space(), *shared.macro_states);
  for (const auto& [name, check] : {std::pair{"C1", &m.c1}, std::pair{"C2", &m.c2}, std::pair{"C3", &m.c3}}) {
    if (check->holds) continue;
    const std::string line = "variant " + variant.variant + ": its macro-states violate " + name + " (" +
                             (check->offenders.empty() ? check->summary : check->offenders.front()) +
                             "); cfq check " + variant.source_file + " lists them";
    if (strict) throw std::invalid_argument("--strict: " + line);
    warn(line);
  }
}

// What the variant's runs share beyond its space: the precomputed flow, the fingerprint and the folders.
void prepare_runs(const scenario::Scenario& variant, const std::filesystem::path& out, Shared& shared) {
  if (learning::learner(variant.learning.algorithm).traits.needs_precomputed_flow) {
    core::Random random(core::derive_seed(variant.seed, variant.variant + "/flow", 0));
    shared.flow =
        std::make_shared<const learning::CompulsoryFlow>(learning::make_flow(shared.layout, random));
    write_flow_maps(*shared.flow, *shared.layout, out / "flow" / file_name(variant.variant));
  }
  shared.fingerprint = fingerprint(variant);
  shared.runs_dir = out / "runs" / file_name(variant.variant);
  if (!variant.output.cache.empty()) {
    shared.cache_dir = std::filesystem::path(variant.output.cache) / "runs" / hex(shared.fingerprint);
    std::filesystem::create_directories(shared.cache_dir);
  }
}

// The files save_first_run writes for a variant, from one output (or cache) directory to another.
void copy_first_run(const std::filesystem::path& from, const std::filesystem::path& to,
                    const std::string& name) {
  const auto options =
      std::filesystem::copy_options::overwrite_existing | std::filesystem::copy_options::recursive;
  for (const std::filesystem::path& part :
       {std::filesystem::path("tables") / name, std::filesystem::path("maps") / (name + ".csv"),
        std::filesystem::path("traces") / (name + ".csv")}) {
    if (!std::filesystem::exists(from / part)) continue;
    std::filesystem::create_directories((to / part).parent_path());
    std::filesystem::copy(from / part, to / part, options);
  }
}

// What the figures show of a variant's first run: its learnt tables (with the scenario to replay them
// against), the map of its cells and greedy actions, and a few greedy episodes as a trace.
void save_first_run(learning::Agent& agent, const scenario::Scenario& variant, const Shared& shared,
                    const std::filesystem::path& out) {
  const std::string name = file_name(variant.variant);
  const learning::LearnerTraits& traits = learning::learner(variant.learning.algorithm).traits;
  if (traits.writes_tables) {
    const std::filesystem::path dir = out / "tables" / name;
    std::filesystem::create_directories(dir);
    agent.save_tables(dir);
    core::write_file_atomically(dir / "scenario.yaml", scenario::to_yaml(variant));
    const bool on_cells = !traits.tables_on_macro_states;
    const auto& lattice = shared.layout->lattice();
    const learning::QTable q =
        learning::load_table("q", on_cells ? lattice.num_cells() : shared.macro_states->count(),
                             lattice.num_actions(), dir / "q.txt");
    write_cell_map(*shared.layout, *shared.macro_states, q, on_cells, out / "maps" / (name + ".csv"));
  }
  RecordingEnvironment recording(world::make_environment(shared.layout));
  core::Random random(core::derive_seed(variant.seed, variant.variant + "/trace", 0));
  for (int e = 0; e < sample_trajectories; ++e) (void)agent.greedy_episode(recording, random);
  recording.write_csv(out / "traces" / (name + ".csv"), *shared.macro_states);
  if (!shared.cache_dir.empty()) copy_first_run(out, shared.cache_dir / "first-run", name);
}

}  // namespace

std::uint64_t run_seed(const scenario::Scenario& variant, int run) {
  return core::derive_seed(variant.seed, variant.variant, static_cast<std::uint64_t>(run));
}

std::uint64_t best_q_key(const scenario::Scenario& variant) {
  // Best-Q runs depend on the environment, the learning parameters and the Best-Q settings, not on the
  // variant's algorithm, macro-states, name or experiment length.
  scenario::Scenario key = variant;
  key.name.clear();
  key.variant.clear();
  key.macro_states = {};
  key.learning.algorithm = "q";
  key.learning.flow = {};
  key.learning.cfq = {};
  key.experiment = {};
  key.experiment.max_steps = variant.experiment.max_steps;
  key.experiment.reference.best_q = variant.experiment.reference.best_q;
  key.output = {};
  return core::derive_seed(0, scenario::to_yaml(key) + scenario::referenced_content(key), 1);
}

std::uint64_t fingerprint(const scenario::Scenario& variant) {
  // The variant's name seeds its runs (run_seed); the scenario's name does not, so two files with the same
  // variant share their records through output.cache.
  scenario::Scenario key = variant;
  key.name.clear();
  key.experiment.runs = 0;
  key.experiment.threads = 0;
  key.output = {};
  return core::derive_seed(
      0, scenario::to_yaml(key) + scenario::referenced_content(key) + "\nvariant: " + variant.variant, 0);
}

std::string file_name(const std::string& variant) {
  std::string name;
  for (const char c : variant) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_' || c == '.';
    name += safe ? c : '_';
  }
  return name.empty() || name[0] == '.' ? "_" + name : name;
}

bool holds_results(const std::filesystem::path& out) {
  std::error_code error;
  if (std::filesystem::exists(out / "curves.csv", error) ||
      std::filesystem::exists(out / "summary.json", error))
    return true;
  const std::filesystem::path runs = out / "runs";
  if (!std::filesystem::is_directory(runs, error)) return false;
  for (const auto& variant : std::filesystem::directory_iterator(runs, error)) {
    if (variant.is_directory() && !std::filesystem::is_empty(variant.path(), error)) return true;
  }
  return false;
}

ExperimentResult run_experiment(const std::vector<scenario::Scenario>& variants,
                                const RunnerOptions& options) {
  const auto started = Clock::now();
  // Results are never replaced silently (the README's third example used to replace the first's).
  if (!options.resume && !options.force && holds_results(options.out)) throw OutputExists(options.out);
  ExperimentResult result;
  int threads =
      options.threads > 0 ? options.threads : (variants.empty() ? 0 : variants.front().experiment.threads);
  if (threads <= 0) threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  threads = std::min(threads,
                     scenario::max_threads);  // the scenario key's cap holds for every caller of the library
  result.threads = threads;

  std::vector<Shared> shared;
  std::vector<Reference> references;
  std::vector<Job> jobs;
  Progress progress;
  // Warnings are said as they arise and kept in the result.
  const auto warn = [&](std::string line) {
    if (options.on_warning) options.on_warning(line);
    result.warnings.push_back(std::move(line));
  };
  // Every variant's space first, and its constraints, before anything is computed or written.
  for (const scenario::Scenario& variant : variants) {
    if (learning::learner(variant.learning.algorithm).traits.external && !options.external_agent) {
      throw std::invalid_argument(
          "variant " + variant.variant +
          ": learning.algorithm python names a Python agent; run it with cfq.run(..., "
          "agent=YourAgent) from Python (docs/python.md)");
    }
    shared.push_back(prepare_space(variant));
    check_macro_constraints(variant, shared.back(), options.strict, warn);
  }
  // A final window longer than the run is the whole run: said once, not left for the user to find.
  for (const scenario::Scenario& variant : variants) {
    if (variant.experiment.episodes >= variant.experiment.final_window) continue;
    warn("experiment.episodes (" + std::to_string(variant.experiment.episodes) +
         ") is below experiment.final_window (" + std::to_string(variant.experiment.final_window) +
         "): the final statistics are over the last " + std::to_string(variant.experiment.episodes) +
         " episodes, the whole run");
    break;
  }
  for (int v = 0; v < static_cast<int>(variants.size()); ++v) {
    const scenario::Scenario& variant = variants[v];
    prepare_runs(variant, options.out, shared[v]);
    const Shared& s = shared[v];
    VariantResult vr;
    vr.scenario = variant;
    vr.states = s.layout->lattice().num_cells();
    vr.free_states = s.layout->free_space().free_count();
    vr.macro_states = s.macro_states->count();
    vr.actions = s.layout->lattice().num_actions();
    vr.runs.resize(variant.experiment.runs);
    if (variant.physics.backend == scenario::Backend::grid && variant.experiment.reference.optimal) {
      vr.optimal_mean_steps = learning::optimal_steps(*s.layout).mean_from_starts;
    }
    if (!options.resume) std::filesystem::remove_all(s.runs_dir);
    std::filesystem::create_directories(s.runs_dir);
    for (int r = 0; r < variant.experiment.runs; ++r) {
      const auto load = [&](const std::filesystem::path& file) {
        LoadedRecord loaded = load_record(s.fingerprint, r, file);
        if (!loaded.problem.empty())
          warn("run record '" + file.string() + "' is unusable (" + loaded.problem + "): run redone");
        return std::move(loaded.record);
      };
      std::optional<RunRecord> record = load(s.runs_dir / numbered("run", r));
      if (!record && !s.cache_dir.empty()) {
        // Another output with the same configuration of this variant computed it already.
        record = load(s.cache_dir / numbered("run", r));
        if (record) save_record(*record, s.fingerprint, r, s.runs_dir / numbered("run", r));
        if (record && r == 0)
          copy_first_run(s.cache_dir / "first-run", options.out, file_name(variant.variant));
      }
      if (record) {
        vr.runs[r] = std::move(*record);
        ++result.runs_resumed;
        ++progress.runs_done;
        progress.episodes_done += variant.experiment.episodes;
      } else {
        jobs.push_back({v, r, -1});
      }
    }
    if (const auto& best_q = variant.experiment.reference.best_q) {
      const std::uint64_t key = best_q_key(variant);
      auto it = std::find_if(references.begin(), references.end(),
                             [&](const Reference& r) { return r.key == key; });
      if (it == references.end()) {
        Reference reference;
        reference.key = key;
        const std::filesystem::path root = variant.output.cache.empty()
                                               ? options.out / "best-q"
                                               : std::filesystem::path(variant.output.cache);
        reference.dir = root / hex(key);
        std::filesystem::create_directories(reference.dir);
        reference.runs.resize(variant.experiment.runs);
        for (int r = 0; r < variant.experiment.runs; ++r) {
          const std::filesystem::path file = reference.dir / numbered("best-q", r);
          const LoadedBestQ loaded = load_best_q_record(key, r, file);
          if (!loaded.problem.empty())
            warn("Best-Q record '" + file.string() + "' is unusable (" + loaded.problem + "): run redone");
          if (loaded.mean_steps) {
            reference.runs[r] = *loaded.mean_steps;
          } else {
            jobs.push_back({v, r, static_cast<int>(references.size())});
            progress.episodes_total += best_q->episodes + best_q->eval_episodes;
            ++progress.runs_total;  // a Best-Q run is a job of its own, counted when done
          }
        }
        references.push_back(std::move(reference));
        it = references.end() - 1;
      }
      it->variants.push_back(v);
    }
    progress.episodes_total += static_cast<long long>(variant.experiment.runs) * variant.experiment.episodes;
    progress.runs_total += variant.experiment.runs;
    result.variants.push_back(std::move(vr));
  }
  // The longest jobs first (Best-Q runs), so that the threads finish together.
  std::stable_partition(jobs.begin(), jobs.end(), [](const Job& j) { return j.reference >= 0; });

  std::atomic<long long> episodes_done{progress.episodes_done};
  std::atomic<int> runs_done{progress.runs_done};
  std::atomic<bool> incomplete{false};
  std::mutex report;
  auto last_report = Clock::now();
  const auto stopped = [&] { return options.stop != nullptr && options.stop->load(); };
  const auto tick = [&] {
    if (!options.on_progress) return;
    std::unique_lock<std::mutex> lock(report, std::try_to_lock);
    if (!lock.owns_lock() || Clock::now() - last_report < std::chrono::milliseconds(200)) return;
    last_report = Clock::now();
    options.on_progress(
        {episodes_done.load(), progress.episodes_total, runs_done.load(), progress.runs_total});
  };
  std::vector<double> job_seconds(jobs.size(), 0.0);
  std::vector<long long> job_decisions(jobs.size(), 0);
  std::exception_ptr
      failure;  // of the lowest-numbered job that failed, so the same input gives the same error
  std::size_t failed_job = jobs.size();

  world::Box2DWorld::prepare_for_threads();  // Box2D's lazily built contact table, before any worker starts
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (stopped() || incomplete.load()) {
      incomplete = true;
      continue;
    }
    const Job job = jobs[j];
    const scenario::Scenario& variant = variants[job.variant];
    const Shared& s = shared[job.variant];
    const auto job_start = Clock::now();
    try {
      if (job.reference >= 0) {
        Reference& reference = references[job.reference];
        const auto& config = *variant.experiment.reference.best_q;
        const learning::BestQRun run =
            learning::best_q_run(s.layout, config, core::derive_seed(variant.seed, "best-q", job.run));
        save_best_q_record(run.mean_steps, reference.key, job.run,
                           reference.dir / numbered("best-q", job.run));
        reference.runs[job.run] = run.mean_steps;
        episodes_done += config.episodes + config.eval_episodes;
      } else {
        const learning::AgentContext context{s.layout, s.macro_states, s.flow};
        const auto agent = learning::learner(variant.learning.algorithm).traits.external
                               ? options.external_agent(context, job.run)
                               : learning::make_agent(context);
        const auto environment = world::make_environment(s.layout);
        core::Random random(run_seed(variant, job.run));
        RunRecorder recorder(variant.experiment.episodes, variant.experiment.block,
                             variant.experiment.final_window);
        bool finished = true;
        for (long long e = 0; e < variant.experiment.episodes; ++e) {
          if (stopped()) {
            finished = false;
            break;
          }
          const learning::EpisodeStats stats = agent->learn_episode(*environment, random, e);
          recorder.add(stats.steps, stats.time, stats.total_reward, stats.collisions);
          ++episodes_done;
          tick();
        }
        if (!finished) {
          incomplete = true;
          continue;
        }
        RunRecord record = recorder.finish();
        job_decisions[j] = record.decisions;
        if (job.run == 0) save_first_run(*agent, variant, s, options.out);
        save_record(record, s.fingerprint, job.run, s.runs_dir / numbered("run", job.run));
        if (!s.cache_dir.empty())
          save_record(record, s.fingerprint, job.run, s.cache_dir / numbered("run", job.run));
        result.variants[job.variant].runs[job.run] = std::move(record);
      }
      ++runs_done;
      tick();
    } catch (...) {
      // A failure keeps its type (an I/O error stays one); the other jobs stop at their next start.
#pragma omp critical(cfq_runner_failure)
      if (j < failed_job) {
        failure = std::current_exception();
        failed_job = j;
      }
      incomplete = true;
    }
    job_seconds[j] = std::chrono::duration<double>(Clock::now() - job_start).count();
  }
  if (failure) std::rethrow_exception(failure);
  for (const Reference& reference : references) {
    for (const int v : reference.variants) result.variants[v].best_q_runs = reference.runs;
  }
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (jobs[j].reference >= 0) continue;
    result.variants[jobs[j].variant].seconds += job_seconds[j];
    result.variants[jobs[j].variant].decisions += job_decisions[j];
  }
  result.complete = !incomplete.load();
  if (options.on_progress) {
    options.on_progress(
        {episodes_done.load(), progress.episodes_total, runs_done.load(), progress.runs_total});
  }
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

}  // namespace cfq::experiment
