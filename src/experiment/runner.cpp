#include "cfq/experiment/runner.hpp"

#include <chrono>

#include "cfq/experiment/execute.hpp"
#include "cfq/experiment/live_curves.hpp"
#include "cfq/experiment/plan.hpp"
#include "cfq/scenario/emit.hpp"
#include "cfq/scenario/referenced_files.hpp"

namespace cfq::experiment {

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
  std::string q_name(1,
                     'q');  // built, not assigned from a literal: GCC 12 warns falsely (-Wrestrict) on that
  key.learning.algorithm.swap(q_name);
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
  const auto started = std::chrono::steady_clock::now();
  Plan plan = plan_experiment(variants, options);
  plan.result.plan_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  // The curves so far, rewritten at most every 2 s as blocks complete (curves.live.csv; removed by
  // write_outputs).
  LiveCurves live(plan, options.out, std::chrono::milliseconds(2000));
  const std::vector<JobOutcome> outcomes = execute_jobs(
      plan, options, [](std::size_t) { return true; }, plan.jobs.empty() ? nullptr : &live);
  return assemble(std::move(plan), outcomes,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
}

std::vector<VariantResult> kept_variants(const std::vector<scenario::Scenario>& variants,
                                         const RunnerOptions& options) {
  if (variants.empty()) return {};
  RunnerOptions reading = options;
  reading.resume = true;
  reading.force = false;
  reading.spaces = nullptr;  // built here: the front door kept only the chosen variants'
  Plan plan = plan_experiment(variants, reading, PlanRole::reader);
  std::vector<char> missing(variants.size(), 0);
  for (const Job& job : plan.jobs) {
    if (job.reference < 0) {
      missing[job.variant] = 1;
      continue;
    }
    for (const int v : plan.references[job.reference].variants) missing[v] = 1;
  }
  plan.jobs.clear();
  ExperimentResult assembled = assemble(std::move(plan), {}, 0.0);
  std::vector<VariantResult> kept;
  for (std::size_t v = 0; v < assembled.variants.size(); ++v) {
    if (!missing[v]) kept.push_back(std::move(assembled.variants[v]));
  }
  return kept;
}

ExperimentResult with_kept(ExperimentResult result, std::vector<VariantResult> kept,
                           const std::vector<std::string>& order) {
  std::vector<VariantResult> all = std::move(result.variants);
  for (VariantResult& v : kept) all.push_back(std::move(v));
  result.variants.clear();
  for (const std::string& name : order) {
    for (VariantResult& v : all) {
      if (v.scenario.variant == name && !v.scenario.variant.empty()) {
        result.variants.push_back(std::move(v));
        v.scenario.variant.clear();  // taken
      }
    }
  }
  return result;
}

}  // namespace cfq::experiment
