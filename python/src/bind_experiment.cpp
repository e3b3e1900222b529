#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "cfq/experiment/load.hpp"
#include "cfq/experiment/outputs.hpp"
#include "cfq/experiment/request.hpp"
#include "cfq/experiment/runner.hpp"
#include "cfq/learning/flow_learning.hpp"
#include "cfq/learning/learners.hpp"
#include "cfq/learning/q_table.hpp"
#include "cfq/learning/value_iteration.hpp"
#include "cfq/scenario/variant_file_name.hpp"
#include "python_agent.hpp"
#include "shared.hpp"

namespace cfq::python {

namespace {

// The curves of a variant as arrays over blocks: the mean over runs, and each run's.
py::dict variant_curves(const experiment::VariantResult& v) {
  const std::size_t runs = v.runs.size();
  const std::size_t blocks = runs == 0 ? 0 : v.runs.front().blocks.size();
  std::vector<long long> end(blocks);
  std::vector<double> steps(runs * blocks), time(runs * blocks), reward(runs * blocks),
      collisions(runs * blocks), restarts(runs * blocks), reached(runs * blocks);
  for (std::size_t r = 0; r < runs; ++r) {
    for (std::size_t b = 0; b < blocks; ++b) {
      const experiment::BlockMeans& m = v.runs[r].blocks[b];
      end[b] = m.end_episode;
      steps[r * blocks + b] = m.means.steps;
      time[r * blocks + b] = m.means.time;
      reward[r * blocks + b] = m.means.reward;
      collisions[r * blocks + b] = m.means.collisions;
      restarts[r * blocks + b] = m.means.restarts;
      reached[r * blocks + b] = m.means.reached_goal;
    }
  }
  const auto shape =
      std::vector<py::ssize_t>{static_cast<py::ssize_t>(runs), static_cast<py::ssize_t>(blocks)};
  py::dict d;
  d["block_end_episode"] = array_of(end, {static_cast<py::ssize_t>(blocks)});
  d["steps"] = array_of(steps, shape);
  d["time_s"] = array_of(time, shape);
  d["return"] = array_of(reward, shape);
  d["collisions"] = array_of(collisions, shape);
  d["restarts"] = array_of(restarts, shape);
  d["reached_goal"] = array_of(reached, shape);
  return d;
}

// A mean over runs as `key` and its standard error as `key_stderr`.
void put_mean(py::dict& d, const std::string& key, const experiment::MeanError& m) {
  d[py::str(key)] = m.mean;
  d[py::str(key + "_stderr")] = m.error;
}

py::dict final_stats(const experiment::VariantResult& v) {
  py::dict d;
  const auto put = [&](const char* key, double experiment::EpisodeMeans::*member) {
    put_mean(d, key, experiment::final_mean(v, member));
  };
  put("steps", &experiment::EpisodeMeans::steps);
  put("time_s", &experiment::EpisodeMeans::time);
  put("return", &experiment::EpisodeMeans::reward);
  put("collisions", &experiment::EpisodeMeans::collisions);
  put("restarts", &experiment::EpisodeMeans::restarts);
  put("reached_goal", &experiment::EpisodeMeans::reached_goal);
  // experiment.evaluation's greedy episodes after learning, as summary.json's "evaluation" (none without
  // them).
  if (v.scenario.experiment.evaluation > 0) {
    py::dict e;
    const auto put_evaluation = [&](const char* key, double experiment::EpisodeMeans::*member) {
      put_mean(e, key, experiment::evaluation_mean(v, member));
    };
    put_evaluation("steps", &experiment::EpisodeMeans::steps);
    put_evaluation("time_s", &experiment::EpisodeMeans::time);
    put_evaluation("return", &experiment::EpisodeMeans::reward);
    put_evaluation("reached_goal", &experiment::EpisodeMeans::reached_goal);
    put_evaluation("collisions", &experiment::EpisodeMeans::collisions);
    e["episodes"] = v.scenario.experiment.evaluation;
    d["evaluation"] = e;
  }
  if (v.optimal_mean_steps) d["optimal_steps"] = *v.optimal_mean_steps;
  if (!v.best_q_runs.empty()) d["best_q_steps"] = experiment::mean_and_error(v.best_q_runs).mean;
  d["states"] = v.states;
  d["macro_states"] = v.macro_states;
  d["actions"] = v.actions;
  d["runs"] = v.runs.size();
  d["decisions"] = v.decisions;  // in this call's runs (resumed ones excluded)
  d["thread_seconds"] = v.seconds;
  return d;
}

py::dict run(const std::string& path, std::optional<int> runs, std::optional<long long> episodes,
             std::optional<int> threads, const std::vector<std::string>& overrides,
             std::optional<std::filesystem::path> out, bool resume, bool force, const py::object& agents,
             const std::vector<std::string>& variant_names) {
  const experiment::LoadedRequest loaded =
      experiment::load_request({path, overrides, variant_names, runs, episodes});
  const std::vector<scenario::Scenario>& variants = loaded.variants;
  experiment::RunnerOptions options;
  options.spaces = loaded.spaces;
  // Without an output directory the runs still need a place for their records: a fresh temporary folder,
  // removed afterwards, so that nothing of an earlier call is resumed.
  const bool temporary = !out;
  options.out = out ? *out
                    : std::filesystem::temp_directory_path() /
                          ("cfq-python-" + std::to_string(reinterpret_cast<std::uintptr_t>(&options)) + "-" +
                           std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  options.threads = threads.value_or(0);
  options.resume = resume;
  options.force = force;
  std::vector<std::string> warnings;
  options.on_warning = [&](const std::string& w) { warnings.push_back(w); };
  if (!agents.is_none()) {
    options.external_agent = [&agents](const learning::AgentContext& context, int run) {
      return make_python_agent(agents, context, run);
    };
  }
  experiment::ExperimentResult result;
  {
    py::gil_scoped_release release;
    try {
      result = experiment::run_experiment(variants, options);
      if (!temporary) experiment::write_outputs(result, options.out);
    } catch (...) {
      if (temporary) std::filesystem::remove_all(options.out);
      throw;
    }
    if (temporary) std::filesystem::remove_all(options.out);
  }
  py::dict curves, summary;
  for (const experiment::VariantResult& v : result.variants) {
    curves[py::str(v.scenario.variant)] = variant_curves(v);
    summary[py::str(v.scenario.variant)] = final_stats(v);
  }
  py::dict d;
  d["curves"] = curves;
  d["summary"] = summary;
  d["warnings"] = warnings;
  d["threads"] = result.threads;
  d["wall_seconds"] = result.wall_seconds;
  d["out"] = out ? py::cast(out->string()) : py::none();
  return d;
}

// A row-major table as a numpy array over its own memory, without a copy: the array owns the table.
py::array_t<double> table_array(learning::QTable table) {
  auto owned = std::make_unique<learning::QTable>(std::move(table));
  const auto rows = static_cast<py::ssize_t>(owned->rows());
  const auto cols = static_cast<py::ssize_t>(owned->cols());
  double* data = owned->data();
  const py::capsule free_table(owned.release(), [](void* p) { delete static_cast<learning::QTable*>(p); });
  return py::array_t<double>(
      {rows, cols},
      {cols * static_cast<py::ssize_t>(sizeof(double)), static_cast<py::ssize_t>(sizeof(double))}, data,
      free_table);
}

py::tuple exact_flow(const scenario::Scenario& s) {
  learning::CompulsoryFlow flow = [&] {
    py::gil_scoped_release release;
    const world::Layout layout(s);
    return learning::exact_flow(layout, s.learning.flow, s.learning.cfq.pi_tf);
  }();
  py::array_t<bool> rtf(flow.num_states());
  for (int c = 0; c < flow.num_states(); ++c) rtf.mutable_at(c) = flow.in_rtf(c);
  return py::make_tuple(table_array(flow.table()), rtf);
}

// The tables a run wrote of a variant's first run (OUT/tables/VARIANT): Q over S or M, and N_TF for CFQ.
py::dict tables(const std::filesystem::path& out, const std::string& variant) {
  const std::filesystem::path dir = out / "tables" / scenario::variant_file_name(variant);
  const Space space = experiment::load_spaces(dir / "scenario.yaml").front();
  const scenario::Scenario& s = space.layout->scenario();
  const learning::Learner& learner = learning::learner(s.learning.algorithm);
  const bool on_macro = learner.traits.tables_on_macro_states;
  py::dict d;
  d["on"] = on_macro ? "M" : "S";
  const learning::TableShape shape =
      learning::table_shape(learner.traits, *space.layout, *space.macro_states);
  d["q"] = table_array(learning::load_table("q", shape.rows, shape.cols, dir / "q.txt"));
  if (std::filesystem::exists(dir / "flow.txt")) {
    learning::CompulsoryFlow flow(*space.layout, s.learning.flow.n_min, s.learning.cfq.pi_tf);
    flow.load_values(dir / "flow.txt");
    d["n_tf"] = table_array(flow.table());
  }
  return d;
}

py::dict optimum(const scenario::Scenario& s) {
  learning::OptimalSteps optimal = [&] {
    py::gil_scoped_release release;
    const world::Layout layout(s);
    return learning::optimal_steps(layout);
  }();
  py::dict d;
  const auto n = static_cast<py::ssize_t>(optimal.steps.size());
  d["steps"] = array_of(optimal.steps, {n});
  d["policy"] = array_of(optimal.policy, {n});
  d["mean_from_starts"] = optimal.mean_from_starts;
  d["sweeps"] = optimal.sweeps;
  return d;
}

}  // namespace

void bind_experiment(py::module_& m) {
  m.def("run", &run, py::arg("path"), py::arg("runs") = py::none(), py::arg("episodes") = py::none(),
        py::arg("threads") = py::none(), py::arg("overrides") = std::vector<std::string>{},
        py::arg("out") = py::none(), py::arg("resume") = false, py::arg("force") = false,
        py::arg("agent") = py::none(), py::arg("variants") = std::vector<std::string>{});
  m.def("exact_flow", &exact_flow, py::arg("scenario"));
  m.def("optimum", &optimum, py::arg("scenario"));
  m.def("tables", &tables, py::arg("out"), py::arg("variant"));
}

}  // namespace cfq::python
