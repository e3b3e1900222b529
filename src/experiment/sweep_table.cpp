#include "cfq/experiment/sweep_table.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <vector>

#include "cfq/core/atomic_file.hpp"
#include "cfq/core/number_text.hpp"
#include "cfq/experiment/outputs.hpp"

namespace cfq::experiment {

namespace {

// The swept keys of the result, in the order they first appear.
std::vector<std::string> swept_keys(const ExperimentResult& result) {
  std::vector<std::string> keys;
  for (const VariantResult& v : result.variants) {
    for (const scenario::SweepCoordinate& c : v.scenario.sweep) {
      if (std::find(keys.begin(), keys.end(), c.key) == keys.end()) keys.push_back(c.key);
    }
  }
  return keys;
}

std::string value_of(const VariantResult& v, const std::string& key) {
  for (const scenario::SweepCoordinate& c : v.scenario.sweep) {
    if (c.key == key) return c.value;
  }
  return "";
}

}  // namespace

bool has_sweep(const ExperimentResult& result) {
  return std::any_of(result.variants.begin(), result.variants.end(),
                     [](const VariantResult& v) { return !v.scenario.sweep.empty(); });
}

std::optional<long long> episodes_to_reach(const VariantResult& variant, double factor) {
  if (!variant.optimal_mean_steps || variant.runs.empty()) return std::nullopt;
  const std::size_t blocks = variant.runs.front().blocks.size();
  for (std::size_t b = 0; b < blocks; ++b) {
    double sum = 0.0;
    for (const RunRecord& r : variant.runs) sum += r.blocks[b].means.steps;
    if (sum / static_cast<double>(variant.runs.size()) <= factor * *variant.optimal_mean_steps)
      return variant.runs.front().blocks[b].end_episode;
  }
  return std::nullopt;
}

void write_sweep_table(const ExperimentResult& result, const std::filesystem::path& out) {
  const std::vector<std::string> keys = swept_keys(result);
  std::ostringstream csv;
  csv << "variant";
  for (const std::string& k : keys) csv << ',' << csv_field(k);
  // macro_states: the count obtained, which a target (macro_states.auto.target) only asks for.
  csv << ",runs,macro_states,final_steps,final_steps_stderr,reached_goal,collisions,collisions_stderr,"
         "optimal_steps,episodes_to_1_5x_optimum,success,contacts\n";
  for (const VariantResult& v : result.variants) {
    if (v.scenario.sweep.empty()) continue;
    const MeanError steps = final_mean(v, &EpisodeMeans::steps);
    const MeanError collisions = final_mean(v, &EpisodeMeans::collisions);
    const MeanError reached = final_mean(v, &EpisodeMeans::reached_goal);
    const std::optional<long long> reach = episodes_to_reach(v, 1.5);
    csv << csv_field(v.scenario.variant);
    for (const std::string& k : keys) csv << ',' << csv_field(value_of(v, k));
    csv << ',' << v.runs.size() << ',' << v.macro_states << ',' << core::number_text(steps.mean) << ','
        << core::number_text(steps.error) << ',' << core::number_text(reached.mean) << ','
        << core::number_text(collisions.mean) << ',' << core::number_text(collisions.error) << ','
        << (v.optimal_mean_steps ? core::number_text(*v.optimal_mean_steps) : "") << ','
        << (reach ? std::to_string(*reach) : "") << ','
        << core::number_text(final_mean(v, &EpisodeMeans::success).mean) << ','
        << core::number_text(final_mean(v, &EpisodeMeans::contacts).mean) << '\n';
  }
  core::write_file_atomically(out / "sweep.csv", csv.str());
}

std::string sweep_table(const ExperimentResult& result) {
  const std::vector<std::string> keys = swept_keys(result);
  std::ostringstream out;
  out << "sweep:";
  for (const std::string& k : keys) out << ' ' << k;
  out << "\n";
  char line[512];
  std::snprintf(line, sizeof line, "%-40s %18s %14s %8s %16s\n", "point", "final steps", "collisions",
                "success", "to 1.5x optimum");
  out << line;
  for (const VariantResult& v : result.variants) {
    if (v.scenario.sweep.empty()) continue;
    const MeanError steps = final_mean(v, &EpisodeMeans::steps);
    const MeanError collisions = final_mean(v, &EpisodeMeans::collisions);
    const std::optional<long long> reach = episodes_to_reach(v, 1.5);
    char steps_text[48], collisions_text[48];
    std::snprintf(steps_text, sizeof steps_text, "%.1f +- %.1f", steps.mean, steps.error);
    std::snprintf(collisions_text, sizeof collisions_text, "%.2f +- %.2f", collisions.mean, collisions.error);
    const std::string reached =
        reach ? std::to_string(*reach) + " episodes" : (v.optimal_mean_steps ? "never" : "-");
    std::snprintf(line, sizeof line, "%-40s %18s %14s %8s %16s\n", v.scenario.variant.c_str(), steps_text,
                  collisions_text, share_text(final_mean(v, &EpisodeMeans::success).mean).c_str(),
                  reached.c_str());
    out << line;
  }
  return out.str();
}

}  // namespace cfq::experiment
