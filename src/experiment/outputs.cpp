#include "cfq/experiment/outputs.hpp"

#include "cfq/experiment/sweep_table.hpp"
#include "cfq/learning/learners.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cfq/core/atomic_file.hpp"
#include "cfq/core/io_error.hpp"
#include "cfq/experiment/persist.hpp"
#include "cfq/experiment/scenario_map.hpp"
#include "cfq/scenario/emit.hpp"

namespace cfq::experiment {

namespace {

std::string format(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

// Mean and standard error over runs of one value of each run.
template <class Value>
MeanError over_runs(const std::vector<RunRecord>& runs, Value value) {
  std::vector<double> values;
  values.reserve(runs.size());
  for (const RunRecord& r : runs) values.push_back(value(r));
  return mean_and_error(values);
}

nlohmann::json means_json(const std::vector<RunRecord>& runs, const EpisodeMeans RunRecord::*window) {
  const auto field = [&](double EpisodeMeans::*member) {
    const MeanError m = over_runs(runs, [&](const RunRecord& r) { return (r.*window).*member; });
    return std::make_pair(m.mean, m.error);
  };
  nlohmann::json j;
  for (const auto& [key, member] :
       {std::pair{"mean_steps", &EpisodeMeans::steps}, std::pair{"mean_time_s", &EpisodeMeans::time},
        std::pair{"mean_return", &EpisodeMeans::reward}, std::pair{"collisions", &EpisodeMeans::collisions},
        std::pair{"restarts", &EpisodeMeans::restarts},
        std::pair{"reached_goal", &EpisodeMeans::reached_goal}}) {
    const auto [mean, error] = field(member);
    j[key] = mean;
    j[std::string(key) + "_stderr"] = error;
  }
  return j;
}

nlohmann::json curve_json(const VariantResult& v) {
  nlohmann::json curve = nlohmann::json::array();
  if (v.runs.empty()) return curve;
  for (std::size_t b = 0; b < v.runs.front().blocks.size(); ++b) {
    const auto block = [&](double EpisodeMeans::*member) {
      return over_runs(v.runs, [&](const RunRecord& r) { return r.blocks[b].means.*member; });
    };
    const MeanError steps = block(&EpisodeMeans::steps);
    const MeanError time = block(&EpisodeMeans::time);
    const MeanError reward = block(&EpisodeMeans::reward);
    const MeanError collisions = block(&EpisodeMeans::collisions);
    const MeanError restarts = block(&EpisodeMeans::restarts);
    const MeanError reached = block(&EpisodeMeans::reached_goal);
    curve.push_back({{"block_end_episode", v.runs.front().blocks[b].end_episode},
                     {"mean_steps", steps.mean},
                     {"mean_steps_stderr", steps.error},
                     {"mean_time_s", time.mean},
                     {"mean_time_s_stderr", time.error},
                     {"mean_return", reward.mean},
                     {"mean_return_stderr", reward.error},
                     {"collisions", collisions.mean},
                     {"collisions_stderr", collisions.error},
                     {"restarts", restarts.mean},
                     {"restarts_stderr", restarts.error},
                     {"reached_goal", reached.mean},
                     {"reached_goal_stderr", reached.error}});
  }
  return curve;
}

std::string algorithm_of(const scenario::Scenario& s) {
  return s.learning.algorithm;
}

}  // namespace

MeanError mean_and_error(const std::vector<double>& values) {
  MeanError m;
  if (values.empty()) return m;
  const double n = static_cast<double>(values.size());
  for (const double v : values) m.mean += v;
  m.mean /= n;
  if (values.size() < 2) return m;
  double squares = 0.0;
  for (const double v : values) squares += (v - m.mean) * (v - m.mean);
  m.error = std::sqrt(squares / (n - 1.0) / n);
  return m;
}

MeanError final_mean(const VariantResult& variant, double EpisodeMeans::*member) {
  return over_runs(variant.runs, [member](const RunRecord& r) { return r.final_window.*member; });
}

MeanError evaluation_mean(const VariantResult& variant, double EpisodeMeans::*member) {
  return over_runs(variant.runs, [member](const RunRecord& r) { return r.evaluation.*member; });
}

void write_cell_map(const world::Layout& layout, const discretisation::MacroStates& macro_states,
                    const learning::QTable& q, bool on_cells, const std::filesystem::path& file) {
  const auto& lattice = layout.lattice();
  std::ostringstream csv;
  csv.precision(9);
  const std::vector<int> colours = macro_colours(lattice, macro_states);
  const std::vector<std::string> names = patch_names(layout);
  std::vector<char> start(static_cast<std::size_t>(lattice.num_cells()), 0);
  for (const int cell : layout.start_cells()) start[static_cast<std::size_t>(cell)] = 1;
  csv << "col,row,x,y,free,goal,patch,macro_state,colour,greedy_action,patch_name,kind,start\n";
  for (int cell = 0; cell < lattice.num_cells(); ++cell) {
    const int m = macro_states.of(cell);
    const int patch = layout.patch_of_cell(cell);
    const int row_index = on_cells ? layout.rest_state(cell) : m;
    int greedy = -1;
    if (row_index >= 0 && q.row(row_index).maxCoeff() > q.row(row_index).minCoeff())
      q.row(row_index).maxCoeff(&greedy);
    const auto centre = lattice.centre(cell);
    csv << lattice.col_of(cell) << ',' << lattice.row_of(cell) << ',' << centre.x() << ',' << centre.y()
        << ',' << (layout.free_space().is_free(cell) ? 1 : 0) << ',' << (layout.is_goal_cell(cell) ? 1 : 0)
        << ',' << patch << ',' << m << ',' << (m >= 0 ? colours[m] : -1) << ',' << greedy << ','
        << (patch >= 0 ? names[static_cast<std::size_t>(patch)] : std::string()) << ','
        << cell_kind_name(cell_kind(layout, cell)) << ',' << int{start[static_cast<std::size_t>(cell)]}
        << '\n';
  }
  core::write_file_atomically(file, csv.str());
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted(1, '"');
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  quoted += '"';
  return quoted;
}

void write_episodes(const ExperimentResult& result, const std::filesystem::path& out) {
  const bool any = std::any_of(result.variants.begin(), result.variants.end(),
                               [](const VariantResult& v) { return v.scenario.output.episodes; });
  if (!any) return;
  core::AtomicFile file(out / "episodes.csv");
  std::ostream& stream = file.stream();
  stream << "variant,run,episode,steps,time_s,return,collisions,restarts,reached_goal\n";
  for (const VariantResult& v : result.variants) {
    if (!v.scenario.output.episodes) continue;
    for (std::size_t r = 0; r < v.runs.size(); ++r) {
      std::ifstream in(episodes_file(runs_folder(out, v.scenario.variant), static_cast<int>(r)),
                       std::ios::binary);
      if (!in)
        throw core::IoError("cannot read the episodes of run " + std::to_string(r) + " of " +
                            v.scenario.variant);
      stream << in.rdbuf();
    }
  }
  file.commit();
}

void write_outputs(const ExperimentResult& result, const std::filesystem::path& out) {
  std::ostringstream curves;
  curves << "variant,run,block_end_episode,mean_steps,mean_time_s,mean_return,collisions,restarts,reached_"
            "goal\n";
  nlohmann::json summary;
  summary["variants"] = nlohmann::json::array();
  std::vector<scenario::Scenario> scenarios;
  for (const VariantResult& v : result.variants) {
    scenarios.push_back(v.scenario);
    for (std::size_t r = 0; r < v.runs.size(); ++r) {
      for (const BlockMeans& b : v.runs[r].blocks) {
        curves << csv_field(v.scenario.variant) << ',' << r << ',' << b.end_episode << ','
               << format(b.means.steps) << ',' << format(b.means.time) << ',' << format(b.means.reward) << ','
               << format(b.means.collisions) << ',' << format(b.means.restarts) << ','
               << format(b.means.reached_goal) << '\n';
      }
    }
    const auto& e = v.scenario.experiment;
    nlohmann::json j{{"name", v.scenario.variant},
                     {"algorithm", algorithm_of(v.scenario)},
                     {"backend", v.scenario.physics.backend},
                     {"states", v.states},
                     {"free_states", v.free_states},
                     {"macro_states", v.macro_states},
                     {"actions", v.actions},
                     {"runs", e.runs},
                     {"episodes", e.episodes},
                     {"block", e.block},
                     {"final_window", e.final_window},
                     {"max_steps", e.max_steps},
                     {"robot_radius", v.scenario.robot.radius},
                     {"tables_on_macro_states", v.learner_traits.tables_on_macro_states},
                     {"curve", curve_json(v)},
                     {"final", means_json(v.runs, &RunRecord::final_window)}};
    // The learnt policy itself: experiment.evaluation greedy episodes per run after learning.
    if (e.evaluation > 0) {
      j["evaluation"] = means_json(v.runs, &RunRecord::evaluation);
      j["evaluation"]["episodes"] = e.evaluation;
    }
    nlohmann::json reference = nlohmann::json::object();
    if (v.optimal_mean_steps) reference["optimal_mean_steps"] = *v.optimal_mean_steps;
    if (!v.best_q_runs.empty()) {
      const MeanError best = mean_and_error(v.best_q_runs);
      reference["best_q_mean_steps"] = best.mean;
      reference["best_q_mean_steps_stderr"] = best.error;
    }
    j["reference"] = reference;
    // Timing is the only part that differs between two runs of the same configuration.
    j["timing"] = {
        {"thread_seconds", v.seconds},
        {"decisions", v.decisions},
        {"decisions_per_second", v.seconds > 0.0 ? static_cast<double>(v.decisions) / v.seconds : 0.0}};
    summary["variants"].push_back(j);
  }
  summary["timing"] = {{"wall_seconds", result.wall_seconds},
                       {"plan_seconds", result.plan_seconds},
                       {"threads", result.threads},
                       {"runs_resumed", result.runs_resumed}};
  core::write_file_atomically(out / "curves.csv", curves.str());
  core::write_file_atomically(out / "summary.json", summary.dump(2) + "\n");
  if (has_sweep(result)) write_sweep_table(result, out);
  write_episodes(result, out);
  core::write_file_atomically(
      out / "config.yaml",
      "# The effective scenario of this output, every default filled (cfq run can run it).\n" +
          scenario::to_yaml(scenarios));
  // The folder is complete: another run may use it (it is refused without --resume or --force).
  if (result.folder_lock) result.folder_lock->release();
}

std::string summary_table(const ExperimentResult& result) {
  // One row per variant; columns as wide as their widest entry, so that long names keep the table aligned.
  std::vector<std::array<std::string, 9>> rows{{"variant", "algorithm", "|S|", "|M|", "final steps", "goal",
                                                "collisions", "reference", "greedy steps (goal)"}};
  // The last column only when some variant ran experiment.evaluation's greedy episodes.
  bool evaluated = false;
  for (const VariantResult& v : result.variants) {
    const MeanError steps = over_runs(v.runs, [](const RunRecord& r) { return r.final_window.steps; });
    const MeanError reached =
        over_runs(v.runs, [](const RunRecord& r) { return r.final_window.reached_goal; });
    const MeanError collisions =
        over_runs(v.runs, [](const RunRecord& r) { return r.final_window.collisions; });
    std::string reference = "-";
    if (v.optimal_mean_steps) reference = "opt " + format(std::round(*v.optimal_mean_steps * 10.0) / 10.0);
    char steps_text[48];
    char reached_text[16];
    char collisions_text[48];
    std::snprintf(steps_text, sizeof steps_text, "%.1f +- %.1f", steps.mean, steps.error);
    // The share of the final window's episodes that reached the goal: the others ended at the step cap.
    std::snprintf(reached_text, sizeof reached_text, "%.0f%%", 100.0 * reached.mean);
    std::snprintf(collisions_text, sizeof collisions_text, "%.2f +- %.2f", collisions.mean, collisions.error);
    // Learners on S (Q-learning, the planners) do not use the macro-states.
    const bool on_cells = !v.learner_traits.tables_on_macro_states;
    std::string greedy = "-";
    if (v.scenario.experiment.evaluation > 0) {
      evaluated = true;
      const MeanError g = evaluation_mean(v, &EpisodeMeans::steps);
      const MeanError g_reached = evaluation_mean(v, &EpisodeMeans::reached_goal);
      char greedy_text[64];
      std::snprintf(greedy_text, sizeof greedy_text, "%.1f +- %.1f (%.0f%%)", g.mean, g.error,
                    100.0 * g_reached.mean);
      greedy = greedy_text;
    }
    rows.push_back({v.scenario.variant, algorithm_of(v.scenario), std::to_string(v.states),
                    on_cells ? "-" : std::to_string(v.macro_states), steps_text, reached_text,
                    collisions_text, reference, greedy});
  }
  const std::size_t columns = evaluated ? 9 : 8;
  std::array<std::size_t, 9> width{};
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < columns; ++c) width[c] = std::max(width[c], row[c].size());
  }
  std::ostringstream out;
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < columns; ++c) {
      // Names to the left, numbers to the right.
      const std::string pad(width[c] - row[c].size(), ' ');
      out << (c == 0 ? "" : "  ") << (c < 2 ? row[c] + pad : pad + row[c]);
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace cfq::experiment
