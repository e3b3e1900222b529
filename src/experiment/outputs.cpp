#include "cfq/experiment/outputs.hpp"

#include "cfq/core/number_text.hpp"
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
#include "cfq/experiment/incidents.hpp"
#include "cfq/experiment/live_curves.hpp"
#include "cfq/experiment/persist.hpp"
#include "cfq/experiment/recording_environment.hpp"
#include "cfq/experiment/scenario_map.hpp"
#include "cfq/experiment/standing.hpp"
#include "cfq/learning/cfq_settings.hpp"
#include "cfq/scenario/emit.hpp"

namespace cfq::experiment {

namespace {

// Mean and standard error over runs of one value of each run.
template <class Value>
MeanError over_runs(const std::vector<RunRecord>& runs, Value value) {
  std::vector<double> values;
  values.reserve(runs.size());
  for (const RunRecord& r : runs) values.push_back(value(r));
  return mean_and_error(values);
}

// Every mean of mean_fields over runs, with its standard error, of the episodes `window` picks of a run.
template <class Window>
nlohmann::json means_json(const std::vector<RunRecord>& runs, Window window) {
  nlohmann::json j = nlohmann::json::object();
  for (const MeanField& f : mean_fields) {
    const MeanError m = over_runs(runs, [&](const RunRecord& r) { return window(r).*f.member; });
    j[std::string(f.key)] = m.mean;
    j[std::string(f.key) + "_stderr"] = m.error;
  }
  return j;
}

nlohmann::json curve_json(const VariantResult& v) {
  nlohmann::json curve = nlohmann::json::array();
  if (v.runs.empty()) return curve;
  for (std::size_t b = 0; b < v.runs.front().blocks.size(); ++b) {
    nlohmann::json point{{"block_end_episode", v.runs.front().blocks[b].end_episode}};
    point.update(
        means_json(v.runs, [b](const RunRecord& r) -> const EpisodeMeans& { return r.blocks[b].means; }));
    curve.push_back(point);
  }
  return curve;
}

// The incidents each run of a variant kept (experiment/incidents.hpp), per run: read once, for summary.json
// and incidents.csv both.
using RunIncidents = std::vector<std::vector<Incident>>;
RunIncidents variant_incidents(const VariantResult& v, const std::filesystem::path& out) {
  RunIncidents runs;
  for (std::size_t r = 0; r < v.runs.size(); ++r)
    runs.push_back(load_incidents(incidents_file(runs_folder(out, v.scenario.variant), static_cast<int>(r))));
  return runs;
}

// A summary of each incident for summary.json.
nlohmann::json incidents_json(const RunIncidents& runs) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t r = 0; r < runs.size(); ++r) {
    for (const Incident& i : runs[r]) {
      nlohmann::json j = incident_summary(i);
      j["run"] = r;
      list.push_back(j);
    }
  }
  return list;
}

// incidents.csv: variant, run, phase and the trace rows of every incident kept (none: no file); `incidents`
// per variant of the result.
void write_incidents(const ExperimentResult& result, const std::vector<RunIncidents>& incidents,
                     const std::filesystem::path& out) {
  std::ostringstream csv;
  bool any = false;
  // With a differential drive among the variants the file has theta, 0 for a holonomic robot's rows.
  const auto differential = [](const VariantResult& v) {
    return v.scenario.robot.drive == scenario::Drive::differential;
  };
  const bool heading = std::any_of(result.variants.begin(), result.variants.end(), differential);
  for (std::size_t k = 0; k < result.variants.size(); ++k) {
    const VariantResult& v = result.variants[k];
    const char* pad = heading && !differential(v) ? ",0" : "";
    for (std::size_t r = 0; r < incidents[k].size(); ++r) {
      for (const Incident& i : incidents[k][r]) {
        std::istringstream rows(i.trace);
        for (std::string line; std::getline(rows, line);) {
          csv << csv_field(v.scenario.variant) << ',' << r << ',' << i.phase << ',' << line << pad << '\n';
          any = true;
        }
      }
    }
  }
  const std::filesystem::path file = out / "incidents.csv";
  std::error_code error;
  if (!any) {
    std::filesystem::remove(file, error);  // no file for a run without incidents, nor one left from before
    return;
  }
  core::write_file_atomically(file, "variant,run,phase," + trace_header(heading) + "\n" + csv.str());
}

std::string algorithm_of(const scenario::Scenario& s) {
  return s.learning.algorithm;
}

// The traits a reader of summary.json asks for, rather than testing a learner's or a backend's name (the
// report's units, its "against" column, which figures a variant has).
nlohmann::json learner_traits_json(const learning::LearnerTraits& t) {
  return {{"tables_on_macro_states", t.tables_on_macro_states},
          {"needs_precomputed_flow", t.needs_precomputed_flow},
          {"writes_tables", t.writes_tables},
          {"external", t.external},
          {"acts_in_directions", t.acts_in_directions},
          {"plans", t.plans}};
}

// Each setting the learner resolved (learning/cfq_settings): what the file gave, what was used, and why.
nlohmann::json resolved_json(const std::vector<learning::ResolvedSetting>& settings) {
  nlohmann::json list = nlohmann::json::array();
  for (const learning::ResolvedSetting& r : settings)
    list.push_back({{"key", r.key}, {"given", r.given}, {"value", r.value}, {"reason", r.reason}});
  return list;
}

// config.yaml's closing comment: each variant's settings as resolved, beside what the file says above.
std::string resolved_comment(const ExperimentResult& result) {
  std::string text;
  for (const VariantResult& v : result.variants) {
    for (const learning::ResolvedSetting& r : v.resolved)
      text += "#   " + v.scenario.variant + ": " + learning::setting_text(r) + "\n";
  }
  return text.empty()
             ? text
             : "\n# Resolved by the learners (auto and unused settings; summary.json's resolved):\n" + text;
}

nlohmann::json backend_traits_json(const world::BackendTraits& t) {
  return {{"continuous_time", t.continuous_time}, {"robot_extent", t.robot_extent},
          {"has_velocity", t.has_velocity},       {"wall_bodies", t.wall_bodies},
          {"continuous_pose", t.continuous_pose}, {"exact_optimum", t.exact_optimum},
          {"contact_margin", t.contact_margin}};
}

// Who won and by how much (experiment/standing): each variant's "against" and the winner, beside the
// variants of summary.json.
void add_standing(const ExperimentResult& result, nlohmann::json& summary) {
  for (std::size_t k = 0; k < result.variants.size(); ++k) {
    const std::optional<Against> a = against(result, k);
    if (a) summary["variants"][k]["against"] = {{"ratio", a->ratio}, {"reference", a->reference}};
  }
  const std::optional<std::size_t> best = winner(result);
  if (best)
    summary["winner"] = {{"variant", result.variants[*best].scenario.variant}, {"rule", winner_rule(result)}};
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

std::string number_field(double v) {
  return core::number_text(v, 10);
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
  stream << episode_columns << '\n';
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
  curves << curves_header();
  nlohmann::json summary;
  summary["variants"] = nlohmann::json::array();
  std::vector<scenario::Scenario> scenarios;
  std::vector<RunIncidents> incidents;
  for (const VariantResult& v : result.variants) {
    scenarios.push_back(v.scenario);
    incidents.push_back(variant_incidents(v, out));
    for (std::size_t r = 0; r < v.runs.size(); ++r) {
      for (const BlockMeans& b : v.runs[r].blocks)
        curves << curves_line(v.scenario.variant, static_cast<int>(r), b);
    }
    const auto& e = v.scenario.experiment;
    nlohmann::json j{
        {"name", v.scenario.variant},
        {"algorithm", algorithm_of(v.scenario)},
        {"backend", v.scenario.physics.backend},
        {"states", v.states},
        {"free_states", v.free_states},
        // The lattice's columns and rows: the report's readers check maps/VARIANT.csv against them before
        // they allocate anything for it.
        {"lattice_cells", {v.scenario.discretisation.cols, v.scenario.discretisation.rows}},
        // The greedy episodes in traces/VARIANT.csv, each at most max_steps decisions and its end: the bound
        // the readers hold a trace to.
        {"traced_episodes", sample_trajectories},
        {"macro_states", v.macro_states},
        {"actions", v.actions},
        {"runs", e.runs},
        {"episodes", e.episodes},
        {"block", e.block},
        {"final_window", e.final_window},
        {"max_steps", e.max_steps},
        {"robot_radius", v.scenario.robot.radius},
        {"tables_on_macro_states", v.learner_traits.tables_on_macro_states},
        {"learner_traits", learner_traits_json(v.learner_traits)},
        {"resolved", resolved_json(v.resolved)},
        {"backend_traits", backend_traits_json(v.backend_traits)},
        {"stuck_time", v.stuck_time},
        {"time_unit", v.backend_traits.continuous_time ? "s" : "steps"},
        {"curve", curve_json(v)},
        {"final",
         means_json(v.runs, [](const RunRecord& r) -> const EpisodeMeans& { return r.final_window; })},
        {"incidents", incidents_json(incidents.back())}};
    // The learnt policy itself: experiment.evaluation greedy episodes per run after learning.
    if (e.evaluation > 0) {
      j["evaluation"] =
          means_json(v.runs, [](const RunRecord& r) -> const EpisodeMeans& { return r.evaluation; });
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
  add_standing(result, summary);
  summary["timing"] = {{"wall_seconds", result.wall_seconds},
                       {"plan_seconds", result.plan_seconds},
                       {"threads", result.threads},
                       {"runs_resumed", result.runs_resumed}};
  core::write_file_atomically(out / "curves.csv", curves.str());
  std::error_code no_live_file;  // the curves of the run under way, superseded
  std::filesystem::remove(out / live_curves_file, no_live_file);
  core::write_file_atomically(out / "summary.json", summary.dump(2) + "\n");
  if (has_sweep(result)) write_sweep_table(result, out);
  write_episodes(result, out);
  write_incidents(result, incidents, out);
  core::write_file_atomically(
      out / "config.yaml",
      "# The effective scenario of this output, every default filled (cfq run can run it).\n" +
          scenario::to_yaml(scenarios) + resolved_comment(result));
  // The folder is complete: another run may use it (it is refused without --resume or --force).
  if (result.folder_lock) result.folder_lock->release();
}

std::string share_text(double share) {
  if (share >= 1.0) return "100%";
  // Rounded down to 0.1 %: 99.96 % is not all.
  char text[16];
  std::snprintf(text, sizeof text, "%.1f%%", std::floor(std::max(share, 0.0) * 1000.0) / 10.0);
  return text;
}

std::string summary_table(const ExperimentResult& result) {
  // One row per variant; columns as wide as their widest entry, so that long names keep the table aligned.
  // Time to the goal only where time is continuous (on the grid world it is the steps); the weighted
  // success is SCT there and SPL on the grid world (docs/results.md).
  const bool timed = std::any_of(result.variants.begin(), result.variants.end(),
                                 [](const VariantResult& v) { return v.backend_traits.continuous_time; });
  const bool evaluated =
      std::any_of(result.variants.begin(), result.variants.end(),
                  [](const VariantResult& v) { return v.scenario.experiment.evaluation > 0; });
  std::vector<std::string> header{"variant", "algorithm", "|S|", "|M|", "final steps"};
  if (timed) header.emplace_back("time (s)");
  for (const char* h : {"goal", "success", "contacts", "SPL", "SCT", "stuck", "reference", "against"})
    header.emplace_back(h);
  if (evaluated) header.emplace_back("greedy: steps, success");
  std::vector<std::vector<std::string>> rows{header};
  const auto plus_minus = [](const MeanError& m, const char* format) {
    char text[64];
    std::snprintf(text, sizeof text, format, m.mean, m.error);
    return std::string(text);
  };
  const std::optional<std::size_t> best = winner(result);
  for (std::size_t k = 0; k < result.variants.size(); ++k) {
    const VariantResult& v = result.variants[k];
    const auto final = [&v](double EpisodeMeans::*member) { return final_mean(v, member); };
    std::string reference = "-";
    if (v.optimal_mean_steps)
      reference = "opt " + number_field(std::round(*v.optimal_mean_steps * 10.0) / 10.0);
    // Learners on S (Q-learning, the planners) do not use the macro-states.
    const bool on_cells = !v.learner_traits.tables_on_macro_states;
    std::vector<std::string> row{v.scenario.variant, algorithm_of(v.scenario), std::to_string(v.states),
                                 on_cells ? "-" : std::to_string(v.macro_states),
                                 plus_minus(final(&EpisodeMeans::steps), "%.1f +- %.1f")};
    if (timed)
      row.push_back(v.backend_traits.continuous_time ? plus_minus(final(&EpisodeMeans::time), "%.2f +- %.2f")
                                                     : "-");
    // The share of the final window's episodes that reached the goal (the others ended at the step cap),
    // and that reached it without touching anything.
    row.push_back(share_text(final(&EpisodeMeans::reached_goal).mean));
    row.push_back(share_text(final(&EpisodeMeans::success).mean));
    row.push_back(plus_minus(final(&EpisodeMeans::contacts), "%.2f +- %.2f"));
    row.push_back(plus_minus(final(&EpisodeMeans::spl), "%.3f"));
    row.push_back(plus_minus(final(&EpisodeMeans::sct), "%.3f"));
    row.push_back(share_text(final(&EpisodeMeans::stuck).mean));
    row.push_back(reference);
    const std::optional<Against> a = against(result, k);
    if (a) {
      char ratio[32];
      std::snprintf(ratio, sizeof ratio, "%.2f x ", a->ratio);
      row.push_back(ratio + a->reference);
    } else {
      row.push_back("-");
    }
    if (evaluated) {
      std::string greedy = "-";
      if (v.scenario.experiment.evaluation > 0) {
        const MeanError g =
            evaluation_mean(v, v.backend_traits.continuous_time ? &EpisodeMeans::time : &EpisodeMeans::steps);
        greedy = plus_minus(g, v.backend_traits.continuous_time ? "%.2f s +- %.2f" : "%.1f +- %.1f") + ", " +
                 share_text(evaluation_mean(v, &EpisodeMeans::success).mean);
      }
      row.push_back(greedy);
    }
    // The winner's name marked, as the report marks its row.
    if (best && *best == k) row[0] += " *";
    rows.push_back(row);
  }
  std::vector<std::size_t> width(header.size(), 0);
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  }
  std::ostringstream out;
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      // Names to the left, numbers to the right.
      const std::string pad(width[c] - row[c].size(), ' ');
      out << (c == 0 ? "" : "  ") << (c < 2 ? row[c] + pad : pad + row[c]);
    }
    out << '\n';
  }
  if (best) out << "* the winner: " << winner_rule(result) << '\n';
  return out.str();
}

}  // namespace cfq::experiment
