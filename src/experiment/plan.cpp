#include "cfq/experiment/plan.hpp"

#include <algorithm>
#include <string>
#include <thread>

#include "cfq/core/checksum.hpp"
#include "cfq/discretisation/constraints.hpp"
#include "cfq/experiment/best_q_record.hpp"
#include "cfq/experiment/flow_maps.hpp"
#include "cfq/experiment/incidents.hpp"
#include "cfq/experiment/persist.hpp"
#include "cfq/learning/cfq_settings.hpp"
#include "cfq/learning/flow_learning.hpp"
#include "cfq/learning/learners.hpp"
#include "cfq/learning/make_agent.hpp"
#include "cfq/learning/value_iteration.hpp"
#include "cfq/scenario/variant_file_name.hpp"

namespace cfq::experiment {

namespace {

int resolved_threads(const std::vector<scenario::Scenario>& variants, const RunnerOptions& options) {
  // The limit the CLI and the scenario key apply, for every caller of the library (Python's cfq.run too).
  if (options.threads < 0 || options.threads > scenario::max_threads) {
    throw std::invalid_argument("threads must be in [0, " + std::to_string(scenario::max_threads) +
                                "], got " + std::to_string(options.threads));
  }
  int threads =
      options.threads > 0 ? options.threads : (variants.empty() ? 0 : variants.front().experiment.threads);
  if (threads <= 0) threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  return std::min(threads, scenario::max_threads);  // the scenario key's cap holds for every caller
}

// The variant's space: its layout and macro-states, as the front door built them, else built here (for every
// variant before anything is written).
VariantSpace prepare_space(const scenario::Scenario& variant, const learning::Learner& learner,
                           const RunnerOptions& options) {
  const Space* built = options.spaces ? options.spaces->find(variant) : nullptr;
  const Space space =
      built != nullptr
          ? *built
          : build_space(variant, options.backends != nullptr ? *options.backends : world::builtin_backends());
  VariantSpace prepared;
  prepared.learner = &learner;
  prepared.layout = space.layout;
  prepared.macro_states = space.macro_states;
  return prepared;
}

// Section 2.2's C1-C3 for the macro-states of a variant that learns on them: one warning per violated
// constraint, or a refusal (std::invalid_argument) when `strict`.
template <typename Warn>
void check_macro_constraints(const scenario::Scenario& variant, const VariantSpace& space, bool strict,
                             Warn warn) {
  if (!space.learner->traits.tables_on_macro_states) return;
  if (const std::string note = discretisation::target_note(learning::macro_states_config(*space.layout),
                                                           space.macro_states->count());
      !note.empty())
    warn("variant " + variant.variant + ": " + note);
  const discretisation::LevelReport m = discretisation::check_macro_level(
      space.layout->lattice(), space.layout->free_space(), *space.macro_states);
  const std::string advice =
      discretisation::partition_advice(learning::macro_states_config(*space.layout), m.all_hold());
  for (const auto& [name, check] : {std::pair{"C1", &m.c1}, std::pair{"C2", &m.c2}, std::pair{"C3", &m.c3}}) {
    if (check->holds) continue;
    std::string line = "variant " + variant.variant + ": its macro-states violate " + name + " (" +
                       (check->offenders.empty() ? check->summary : check->offenders.front()) +
                       "); cfq check " + variant.source_file + " lists them";
    if (!advice.empty()) line += "; " + advice;
    if (strict) throw std::invalid_argument("--strict: " + line);
    warn(line);
  }
}

// What the variant's runs share beyond its space: the precomputed flow, the fingerprint and the folders.
void prepare_runs(const scenario::Scenario& variant, const std::filesystem::path& out, PlanRole role,
                  VariantSpace& space) {
  if (space.learner->traits.needs_precomputed_flow) {
    core::Random random(core::derive_seed(variant.seed, variant.variant + "/flow", 0));
    space.flow = std::make_shared<const learning::CompulsoryFlow>(learning::make_flow(space.layout, random));
    if (role == PlanRole::writer)
      write_flow_maps(*space.flow, *space.layout,
                      out / "flow" / scenario::variant_file_name(variant.variant));
  }
  space.fingerprint = fingerprint(variant);
  space.runs_dir = runs_folder(out, variant.variant);
  if (!variant.output.cache.empty()) {
    space.cache_dir = std::filesystem::path(variant.output.cache) / "runs" / core::hex(space.fingerprint);
    if (role == PlanRole::writer) std::filesystem::create_directories(space.cache_dir);
  }
}

template <typename Warn>
void plan_runs(Plan& plan, int v, const RunnerOptions& options, PlanRole role, Warn warn) {
  const scenario::Scenario& variant = plan.variants[v];
  const VariantSpace& s = plan.spaces[v];
  VariantResult vr;
  vr.scenario = variant;
  vr.learner_traits = s.learner->traits;
  vr.backend_traits = s.layout->backend().traits;
  vr.stuck_time = s.layout->stuck_time();
  vr.resolved = learning::resolved_settings(*s.learner, {s.layout, s.macro_states, s.flow});
  for (const learning::ResolvedSetting& r : vr.resolved) {
    if (r.unused)
      warn("variant " + variant.variant + ": " + r.key + " is set to " + r.given + " but " + r.reason);
  }
  vr.states = s.layout->num_states();
  vr.free_states = s.layout->free_space().free_count();
  vr.macro_states = s.macro_states->count();
  vr.actions = s.layout->num_actions();
  vr.runs.resize(variant.experiment.runs);
  if (s.layout->backend().traits.exact_optimum && variant.experiment.reference.optimal) {
    vr.optimal_mean_steps = learning::optimal_steps(*s.layout).mean_from_starts;
  }
  if (role == PlanRole::writer) {
    if (!options.resume) std::filesystem::remove_all(s.runs_dir);
    std::filesystem::create_directories(s.runs_dir);
  }
  const RecordShape shape = record_shape_of(variant);
  for (int r = 0; r < variant.experiment.runs; ++r) {
    const auto load = [&](const std::filesystem::path& file) {
      LoadedRecord loaded = load_record(s.fingerprint, r, shape, file);
      if (!loaded.problem.empty())
        warn("run record '" + file.string() + "' is unusable (" + loaded.problem + "): run redone");
      return std::move(loaded.record);
    };
    std::optional<RunRecord> record = load(s.runs_dir / numbered("run", r));
    if (record && r == 0) {
      // The first run's tables, maps and traces are outputs too: edited or deleted, the run is redone.
      if (const std::string problem =
              first_run_problem(options.out, scenario::variant_file_name(variant.variant), s.runs_dir);
          !problem.empty()) {
        warn("run record '" + (s.runs_dir / numbered("run", r)).string() + "' is of the first run, and " +
             problem + ": run redone");
        record.reset();
      }
    }
    if (record && variant.output.episodes && !std::filesystem::exists(episodes_file(s.runs_dir, r))) {
      warn("run record '" + (s.runs_dir / numbered("run", r)).string() +
           "' has no episodes file (output.episodes): run redone");
      record.reset();
    }
    if (!record && !s.cache_dir.empty() && !variant.output.episodes) {
      // Another output with the same configuration of this variant computed it already. Without its incidents
      // (a cache written before they were kept) it is computed again, so that none is lost.
      record = load(s.cache_dir / numbered("run", r));
      if (record && !std::filesystem::exists(incidents_file(s.cache_dir, r))) record.reset();
      if (record && role == PlanRole::writer) {
        save_incidents(load_incidents(incidents_file(s.cache_dir, r)), incidents_file(s.runs_dir, r));
        save_record(*record, s.fingerprint, r, s.runs_dir / numbered("run", r));
        if (r == 0) {
          copy_first_run(s.cache_dir / "first-run", options.out,
                         scenario::variant_file_name(variant.variant));
          write_first_run_manifest(options.out, scenario::variant_file_name(variant.variant), s.runs_dir);
        }
      }
    }
    if (record) {
      vr.runs[r] = std::move(*record);
      ++plan.result.runs_resumed;
      ++plan.progress.runs_done;
      ++plan.progress.runs_resumed;
      plan.progress.episodes_done += variant.experiment.episodes;
    } else {
      plan.jobs.push_back({v, r, -1});
    }
  }
  plan.progress.episodes_total +=
      static_cast<long long>(variant.experiment.runs) * variant.experiment.episodes;
  plan.progress.runs_total += variant.experiment.runs;
  plan.result.variants.push_back(std::move(vr));
}

template <typename Warn>
void plan_best_q(Plan& plan, int v, const RunnerOptions& options, PlanRole role, Warn warn) {
  const scenario::Scenario& variant = plan.variants[v];
  const auto& best_q = variant.experiment.reference.best_q;
  if (!best_q) return;
  const std::uint64_t key = best_q_key(variant);
  auto it = std::find_if(plan.references.begin(), plan.references.end(),
                         [&](const Reference& r) { return r.key == key; });
  if (it == plan.references.end()) {
    Reference reference;
    reference.key = key;
    const std::filesystem::path root =
        variant.output.cache.empty() ? options.out / "best-q" : std::filesystem::path(variant.output.cache);
    reference.dir = root / core::hex(key);
    if (role == PlanRole::writer) std::filesystem::create_directories(reference.dir);
    reference.runs.resize(variant.experiment.runs);
    for (int r = 0; r < variant.experiment.runs; ++r) {
      const std::filesystem::path file = reference.dir / numbered("best-q", r);
      const LoadedBestQ loaded = load_best_q_record(key, r, file);
      if (!loaded.problem.empty())
        warn("Best-Q record '" + file.string() + "' is unusable (" + loaded.problem + "): run redone");
      if (loaded.mean_steps) {
        reference.runs[r] = *loaded.mean_steps;
      } else {
        plan.jobs.push_back({v, r, static_cast<int>(plan.references.size())});
        plan.progress.episodes_total += best_q->episodes + best_q->eval_episodes;
        ++plan.progress.runs_total;  // a Best-Q run is a job of its own, counted when done
      }
    }
    plan.references.push_back(std::move(reference));
    it = plan.references.end() - 1;
  }
  it->variants.push_back(v);
}

}  // namespace

RecordShape record_shape_of(const scenario::Scenario& variant) {
  const scenario::ExperimentConfig& e = variant.experiment;
  return record_shape(e.episodes, e.block, e.final_window, e.max_steps, e.evaluation);
}

namespace {

// A file written atomically is FILE.tmp.PID until it is complete (core::AtomicFile). Under the folder's lock,
// one that is there is left by a run that was killed: removed, so that a resumed folder holds only outputs.
void remove_stale_temporaries(const std::filesystem::path& out) {
  std::error_code ec;
  std::vector<std::filesystem::path> stale;
  for (auto it = std::filesystem::recursive_directory_iterator(out, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::size_t at = name.rfind(".tmp.");
    if (at == std::string::npos || at + 5 == name.size() || !it->is_regular_file(ec)) continue;
    if (name.find_first_not_of("0123456789", at + 5) == std::string::npos) stale.push_back(it->path());
  }
  for (const std::filesystem::path& file : stale) std::filesystem::remove(file, ec);
}

}  // namespace

Plan plan_experiment(const std::vector<scenario::Scenario>& variants, const RunnerOptions& options,
                     PlanRole role) {
  Plan plan;
  if (role == PlanRole::writer) {
    plan.result.folder_lock = std::make_shared<core::FolderLock>(options.out);
    // Results are never replaced silently (the README's third example used to replace the first's).
    if (!options.resume && !options.force && holds_results(options.out)) throw OutputExists(options.out);
    remove_stale_temporaries(options.out);
  }
  plan.variants = variants;
  plan.result.threads = resolved_threads(variants, options);
  // Warnings are said as they arise and kept in the result, by the writer only.
  const auto warn = [&](std::string line) {
    if (role != PlanRole::writer) return;
    if (options.on_warning) options.on_warning(line);
    plan.result.warnings.push_back(std::move(line));
  };
  // Every variant's space first, and its constraints, before anything is computed or written.
  for (const scenario::Scenario& variant : variants) {
    const learning::Learner& learner = learning::learner(variant.learning.algorithm);
    if (learner.traits.external && !options.external_agent) {
      throw std::invalid_argument(
          "variant " + variant.variant +
          ": learning.algorithm python names a Python agent; run it with cfq.run(..., "
          "agent=YourAgent) from Python (docs/python.md)");  // refused before any space is built
    }
    plan.spaces.push_back(prepare_space(variant, learner, options));
    check_macro_constraints(variant, plan.spaces.back(), options.strict, warn);
    if (const std::string note = world::coarse_cells_note(*plan.spaces.back().layout); !note.empty())
      warn("variant " + variant.variant + ": " + note);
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
    prepare_runs(variants[v], options.out, role, plan.spaces[v]);
    plan_runs(plan, v, options, role, warn);
    plan_best_q(plan, v, options, role, warn);
  }
  // The longest jobs first (Best-Q runs), so that the threads finish together.
  std::stable_partition(plan.jobs.begin(), plan.jobs.end(), [](const Job& j) { return j.reference >= 0; });
  return plan;
}

}  // namespace cfq::experiment
