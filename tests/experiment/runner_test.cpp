#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "cfq/experiment/incidents.hpp"
#include "cfq/experiment/live_curves.hpp"
#include "cfq/experiment/load.hpp"
#include "cfq/experiment/outputs.hpp"
#include "cfq/experiment/runner.hpp"
#include "cfq/scenario/loader.hpp"
#include "cfq/scenario/variant_selection.hpp"
#include "support/temp_dir.hpp"

using namespace cfq;

namespace {

std::vector<scenario::Scenario> small_experiment(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> overrides{"physics.backend=grid",       "experiment.runs=6",
                                     "experiment.episodes=120",    "experiment.block=25",
                                     "experiment.final_window=30", "experiment.reference.optimal=true"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return experiment::load_scenarios(test::source_dir() / "scenarios/house.yaml", overrides);
}

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// summary.json without its timing, the one part that differs between two runs of one configuration.
nlohmann::json untimed_summary(const std::filesystem::path& out) {
  nlohmann::json j = nlohmann::json::parse(read(out / "summary.json"));
  j.erase("timing");
  for (auto& v : j["variants"]) v.erase("timing");
  return j;
}

experiment::ExperimentResult run(const std::vector<scenario::Scenario>& variants,
                                 const std::filesystem::path& out, int threads, bool resume = false,
                                 const std::atomic<bool>* stop = nullptr) {
  experiment::RunnerOptions options;
  options.out = out;
  options.threads = threads;
  options.resume = resume;
  options.stop = stop;
  experiment::ExperimentResult result = experiment::run_experiment(variants, options);
  if (result.complete) experiment::write_outputs(result, out);
  return result;
}

}  // namespace

TEST_CASE("one and two threads give byte-identical outputs", "[experiment][runner]") {
  test::TempDir dir;
  const auto variants = small_experiment();
  (void)run(variants, dir.path() / "one", 1);
  (void)run(variants, dir.path() / "two", 2);
  const std::string curves = read(dir.path() / "one" / "curves.csv");
  CHECK(curves.size() > 1000);
  CHECK(curves == read(dir.path() / "two" / "curves.csv"));
  CHECK(untimed_summary(dir.path() / "one") == untimed_summary(dir.path() / "two"));
  CHECK(read(dir.path() / "one" / "config.yaml") == read(dir.path() / "two" / "config.yaml"));
  CHECK(read(dir.path() / "one" / "tables/cfq-16/q.txt") == read(dir.path() / "two" / "tables/cfq-16/q.txt"));
}

TEST_CASE("an interrupted and resumed experiment ends byte-identical to an uninterrupted one",
          "[experiment][runner]") {
  test::TempDir dir;
  const auto variants = small_experiment({"experiment.runs=12", "experiment.episodes=400"});
  (void)run(variants, dir.path() / "whole", 2);

  // Stop as soon as the first run record is on disk.
  std::atomic<bool> stop{false};
  experiment::ExperimentResult first;
  std::thread worker([&] { first = run(variants, dir.path() / "parts", 2, false, &stop); });
  const auto records = dir.path() / "parts" / "runs" / "q-100x100";
  while (!stop) {
    std::error_code ec;
    if (std::filesystem::exists(records / "run-00000.txt", ec)) stop = true;
    std::this_thread::yield();
  }
  worker.join();
  first.folder_lock.reset();  // as the stopped process would have ended
  if (first.complete) {
    // The machine finished everything before the stop was seen: drop records by hand to resume from.
    WARN("the experiment completed before the stop; removing records instead");
    for (const char* name : {"run-00003.txt", "run-00007.txt"}) std::filesystem::remove(records / name);
  } else {
    CHECK_FALSE(std::filesystem::exists(dir.path() / "parts" / "curves.csv"));
  }
  const experiment::ExperimentResult resumed = run(variants, dir.path() / "parts", 2, true);
  CHECK(resumed.complete);
  CHECK(resumed.runs_resumed > 0);
  CHECK(resumed.runs_resumed < 48);
  CHECK(read(dir.path() / "parts" / "curves.csv") == read(dir.path() / "whole" / "curves.csv"));
  CHECK(untimed_summary(dir.path() / "parts") == untimed_summary(dir.path() / "whole"));
}

TEST_CASE("a stop before the start keeps nothing and reports the experiment incomplete",
          "[experiment][runner]") {
  test::TempDir dir;
  const std::atomic<bool> stop{true};
  const auto result = run(small_experiment(), dir.path(), 2, false, &stop);
  CHECK_FALSE(result.complete);
  CHECK(std::filesystem::is_empty(dir.path() / "runs" / "cfq-16"));
}

TEST_CASE("resuming records of another configuration is refused", "[experiment][runner]") {
  test::TempDir dir;
  (void)run(small_experiment(), dir.path(), 2);
  CHECK_THROWS_WITH(run(small_experiment({"learning.gamma=0.9"}), dir.path(), 2, true),
                    Catch::Contains("another configuration") && Catch::Contains("--force"));
}

TEST_CASE("summary.json has the documented fields", "[experiment][runner]") {
  test::TempDir dir;
  (void)run(small_experiment(), dir.path(), 2);
  const nlohmann::json j = nlohmann::json::parse(read(dir.path() / "summary.json"));
  REQUIRE(j["variants"].size() == 5);  // the house's four learners and planner-ground
  for (const auto& v : j["variants"]) {
    for (const char* key : {"name",
                            "algorithm",
                            "states",
                            "macro_states",
                            "actions",
                            "runs",
                            "episodes",
                            "block",
                            "max_steps",
                            "robot_radius",
                            "tables_on_macro_states",
                            "stuck_time",
                            "time_unit",
                            "curve",
                            "final",
                            "incidents",
                            "reference",
                            "timing",
                            "learner_traits",
                            "backend_traits",
                            "resolved"}) {
      INFO(key);
      CHECK(v.contains(key));
    }
    CHECK(v["runs"] == 6);
    CHECK(v["curve"].size() == 5);  // 120 episodes in blocks of 25: 25, 50, 75, 100, 120
    CHECK(v["curve"].back()["block_end_episode"] == 120);
    for (const char* key : {"mean_steps", "mean_time_s", "mean_return", "collisions", "mean_steps_stderr",
                            "reached_goal", "contacts", "contact_time", "collided", "success",
                            "success_stderr", "spl", "sct", "path_length_m", "stuck"}) {
      INFO(key);
      CHECK(v["final"].contains(key));
    }
    for (const char* share : {"collided", "success", "spl", "sct", "stuck"}) {
      INFO(share);
      CHECK(v["final"][share].get<double>() >= 0.0);
      CHECK(v["final"][share].get<double>() <= 1.0);
    }
    // On the grid world time is counted in steps, and stuck_time (auto) is the longest reference of a start:
    // the house's farthest cell is more than 100 moves from the goal.
    CHECK(v["time_unit"] == "steps");
    CHECK(v["stuck_time"].get<double>() > 100.0);
    CHECK(v["reference"]["optimal_mean_steps"].get<double>() == Approx(63.6).epsilon(0.01));
    CHECK(v["timing"]["decisions_per_second"].get<double>() > 0.0);
    // On the grid world one step is one time unit: time equals steps, return is minus the steps.
    CHECK(v["final"]["mean_time_s"].get<double>() == Approx(v["final"]["mean_steps"].get<double>()));
    CHECK(v["final"]["mean_return"].get<double>() == Approx(-v["final"]["mean_steps"].get<double>()));
    // The traits a reader asks for instead of names: only the planner plans; the grid world counts steps.
    CHECK(v["learner_traits"]["plans"] == (v["algorithm"] == "planner-ground"));
    CHECK(v["learner_traits"]["tables_on_macro_states"] == v["tables_on_macro_states"]);
    CHECK(v["backend_traits"]["continuous_time"] == false);
    // With the optimum known, every variant stands against it.
    CHECK(v["against"]["reference"] == "optimum");
    CHECK(v["against"]["ratio"].get<double>() == Approx(v["final"]["mean_steps"].get<double>() /
                                                        v["reference"]["optimal_mean_steps"].get<double>()));
  }
  // CFQ's settings as resolved on the grid world: R13's replay (learning/cfq_settings).
  bool planning = false;
  for (const auto& r : j["variants"][2]["resolved"]) {
    if (r["key"] != "learning.cfq.planning") continue;
    planning = true;
    CHECK(r["given"] == "auto");
    CHECK(r["value"] == "replay");
  }
  CHECK(planning);
  // Q-learning on S resolves only what every run does: the time unit, the stuck time, the schedules (S1).
  std::vector<std::string> q_keys;
  for (const auto& r : j["variants"][0]["resolved"]) q_keys.push_back(r["key"]);
  CHECK(q_keys == std::vector<std::string>{"learning.time_unit", "experiment.stuck_time",
                                           "learning.alpha.decay", "learning.epsilon.decay"});
  CHECK(j["variants"][0]["resolved"][0]["value"] == "1 step");
  REQUIRE(j.contains("winner"));
  CHECK(j["winner"]["variant"] != "planner-ground");
  CHECK(j["variants"][0]["algorithm"] == "q");
  CHECK(j["variants"][0]["states"] == 10000);
  CHECK(j["variants"][2]["macro_states"] == 16);
  // The curve's points are means over runs of curves.csv's rows.
  const std::string curves = read(dir.path() / "curves.csv");
  CHECK(curves.rfind("variant,run,block_end_episode,mean_steps,mean_time_s,mean_return,collisions,restarts,"
                     "reached_goal,contacts,contact_time,collided,success,spl,sct,path_length_m,stuck\n",
                     0) == 0);
}

TEST_CASE("a corrupt run record is reported and redone, and the outputs end as if it never was",
          "[experiment][runner]") {
  test::TempDir dir;
  const auto variants = small_experiment();
  (void)run(variants, dir.path() / "whole", 2);
  const auto records = dir.path() / "whole" / "runs" / "cfq-16";
  const std::string curves = read(dir.path() / "whole" / "curves.csv");
  // One digit changed, a block deleted with its count fixed, a record truncated, two records swapped.
  std::string text = read(records / "run-00001.txt");
  const std::size_t digit = text.find_first_of("123456789", text.find('\n') + 1);
  text[digit] = text[digit] == '9' ? '8' : static_cast<char>(text[digit] + 1);
  std::ofstream(records / "run-00001.txt", std::ios::binary) << text;
  text = read(records / "run-00002.txt");
  const std::size_t line = text.find('\n') + 1;
  text.erase(line, text.find('\n', line) + 1 - line);
  std::ofstream(records / "run-00002.txt", std::ios::binary) << text;
  text = read(records / "run-00003.txt");
  std::ofstream(records / "run-00003.txt", std::ios::binary) << text.substr(0, text.size() / 2);
  std::filesystem::rename(records / "run-00004.txt", records / "swap.txt");
  std::filesystem::rename(records / "run-00005.txt", records / "run-00004.txt");
  std::filesystem::rename(records / "swap.txt", records / "run-00005.txt");
  const experiment::ExperimentResult resumed = run(variants, dir.path() / "whole", 2, true);
  CHECK(resumed.complete);
  REQUIRE(resumed.warnings.size() == 5);
  for (const std::string& warning : resumed.warnings) CHECK_THAT(warning, Catch::Contains("run redone"));
  CHECK_THAT(resumed.warnings[0], Catch::Contains("does not match its checksum"));
  CHECK_THAT(resumed.warnings[3], Catch::Contains("it is the record of run 5, not of run 4"));
  CHECK(resumed.runs_resumed == static_cast<int>(variants.size()) * 6 - 5);
  CHECK(read(dir.path() / "whole" / "curves.csv") == curves);
}

TEST_CASE("a corrupt Best-Q record is reported and redone, and the outputs end as if it never was",
          "[experiment][runner]") {
  test::TempDir dir;
  const auto variants = small_experiment(
      {"experiment.runs=3", "experiment.reference.best_q={episodes: 200, eval_episodes: 20}"});
  (void)run(variants, dir.path() / "whole", 2);
  const std::string summary = untimed_summary(dir.path() / "whole").dump();
  std::filesystem::path folder;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path() / "whole" / "best-q"))
    folder = entry.path();
  REQUIRE(std::filesystem::exists(folder / "best-q-00000.txt"));
  // One digit of the mean changed; two records swapped.
  std::string text = read(folder / "best-q-00000.txt");
  const std::size_t digit = text.find_first_of("123456789", text.rfind(' ', text.rfind(' ') - 1) + 1);
  text[digit] = text[digit] == '9' ? '8' : static_cast<char>(text[digit] + 1);
  std::ofstream(folder / "best-q-00000.txt", std::ios::binary) << text;
  std::filesystem::rename(folder / "best-q-00001.txt", folder / "swap.txt");
  std::filesystem::rename(folder / "best-q-00002.txt", folder / "best-q-00001.txt");
  std::filesystem::rename(folder / "swap.txt", folder / "best-q-00002.txt");
  const experiment::ExperimentResult resumed = run(variants, dir.path() / "whole", 2, true);
  CHECK(resumed.complete);
  REQUIRE(resumed.warnings.size() == 3);
  CHECK_THAT(resumed.warnings[0],
             Catch::Contains("Best-Q record") && Catch::Contains("does not match its checksum"));
  CHECK_THAT(resumed.warnings[1], Catch::Contains("it is the record of run 2, not of run 1"));
  CHECK(untimed_summary(dir.path() / "whole").dump() == summary);
}

TEST_CASE("an output folder that holds results is refused without resume or force", "[experiment][runner]") {
  test::TempDir dir;
  const auto variants = small_experiment({"experiment.runs=1", "experiment.episodes=20"});
  (void)run(variants, dir.path() / "out", 2);
  CHECK(experiment::holds_results(dir.path() / "out"));
  CHECK_FALSE(experiment::holds_results(dir.path() / "empty"));
  CHECK_THROWS_MATCHES(
      run(variants, dir.path() / "out", 2), experiment::OutputExists,
      Catch::Message("output directory '" + (dir.path() / "out").string() +
                     "' already holds results: --resume continues them, --force replaces them"));
  CHECK(run(variants, dir.path() / "out", 2, true).runs_resumed == static_cast<int>(variants.size()));
  experiment::RunnerOptions options;
  options.out = dir.path() / "out";
  options.force = true;
  CHECK(experiment::run_experiment(variants, options).runs_resumed == 0);
}

TEST_CASE("a final window longer than the run is said once", "[experiment][runner]") {
  test::TempDir dir;
  const auto result = run(small_experiment({"experiment.runs=1", "experiment.episodes=20"}), dir.path(), 2);
  REQUIRE(result.warnings.size() == 1);  // four variants, one line
  CHECK(result.warnings[0] ==
        "experiment.episodes (20) is below experiment.final_window (30): the final statistics are over the "
        "last 20 "
        "episodes, the whole run");
}

TEST_CASE("output.episodes writes every episode, and a record without its episodes is redone",
          "[experiment][runner]") {
  test::TempDir dir;
  const auto variants =
      small_experiment({"experiment.runs=2", "experiment.episodes=40", "output.episodes=true"});
  (void)run(variants, dir.path() / "out", 2);
  const std::string text = read(dir.path() / "out" / "episodes.csv");
  std::istringstream lines(text);
  std::string header;
  std::getline(lines, header);
  CHECK(header == experiment::episode_columns);
  std::map<std::string, long long> steps_per_variant;
  long long rows = 0;
  for (std::string line; std::getline(lines, line); ++rows) {
    const std::string variant = line.substr(0, line.find(','));
    std::istringstream fields(line.substr(line.find(',') + 1));
    std::string run, episode, steps;
    std::getline(fields, run, ',');
    std::getline(fields, episode, ',');
    std::getline(fields, steps, ',');
    steps_per_variant[variant] += std::stoll(steps);
  }
  CHECK(rows == static_cast<long long>(variants.size()) * 2 * 40);  // every variant, two runs, forty episodes
  // The episodes add up to the curves' blocks: mean steps x block size, over the runs.
  const nlohmann::json summary = nlohmann::json::parse(read(dir.path() / "out" / "summary.json"));
  for (const auto& v : summary["variants"]) {
    const long long decisions = v["timing"]["decisions"].get<long long>();
    CHECK(steps_per_variant[v["name"].get<std::string>()] == decisions);
  }
  std::filesystem::remove(dir.path() / "out" / "runs" / "cfq-16" / "episodes-00001.csv");
  const experiment::ExperimentResult resumed = run(variants, dir.path() / "out", 2, true);
  REQUIRE(resumed.warnings.size() == 1);
  CHECK_THAT(resumed.warnings[0], Catch::Contains("has no episodes file (output.episodes): run redone"));
  CHECK(resumed.runs_resumed == static_cast<int>(variants.size()) * 2 - 1);
  CHECK(read(dir.path() / "out" / "episodes.csv") == text);
}

TEST_CASE("restarts at a cliff are counted per episode, in the curves, the final window and episodes.csv",
          "[experiment][runner]") {
  test::TempDir dir;
  const auto variants = experiment::load_scenarios(dir.write("cliff.yaml", R"(name: cliff
world:
  bounds: [0, 0, 10, 10]
  ground: {patches: [{name: cliff, rect: [3, 0, 7, 7], reset_to_start: true}]}
goal: {rect: [9, 0, 10, 1]}
start: {points: [[0.5, 0.5]]}
physics: {backend: grid}
discretisation: {cells: [10, 10]}
macro_states: {uniform: [2, 2]}
experiment: {runs: 2, episodes: 40, block: 20, final_window: 20, max_steps: 2000}
output: {episodes: true}
variants:
  - {name: q, learning: {algorithm: q}}
)"));
  (void)run(variants, dir.path() / "out", 2);
  std::istringstream lines(read(dir.path() / "out" / "episodes.csv"));
  std::string line;
  std::getline(lines, line);
  const std::size_t columns = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
  double restarts = 0.0;
  double last_window = 0.0;
  for (long long row = 0; std::getline(lines, line); ++row) {
    std::vector<std::string> fields;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
    if (line.back() == ',') fields.emplace_back();  // getline leaves out the empty field after a last comma
    REQUIRE(fields.size() == columns);
    restarts += std::stod(fields[7]);
    if (std::stoll(fields[2]) >= 20) last_window += std::stod(fields[7]);
  }
  CHECK(restarts > 0.0);  // Q-learning from scratch walks into the cliff
  const nlohmann::json summary = nlohmann::json::parse(read(dir.path() / "out" / "summary.json"));
  const auto& v = summary["variants"][0];
  double curve = 0.0;
  for (const auto& block : v["curve"]) curve += block["restarts"].get<double>() * 20.0 * 2.0;
  CHECK(curve == Approx(restarts));
  CHECK(v["final"]["restarts"].get<double>() == Approx(last_window / 40.0));
  const std::string curves = read(dir.path() / "out" / "curves.csv");
  CHECK(curves.rfind("variant,run,block_end_episode,mean_steps,mean_time_s,mean_return,collisions,restarts,"
                     "reached_goal,contacts,contact_time,collided,success,spl,sct,path_length_m,stuck\n",
                     0) == 0);
}

TEST_CASE("the share of episodes that reach the goal is in the curves, the final window and the table",
          "[experiment][runner]") {
  // Q-learning from scratch on the house with a cap of 300 steps: early episodes end at the cap, later ones
  // reach the goal (the optimum is 63.6 steps), so the share lies strictly between 0 and 1.
  test::TempDir dir;
  std::vector<scenario::Scenario> variants = experiment::load_scenarios(
      test::source_dir() / "scenarios/house.yaml",
      {"physics.backend=grid", "experiment.runs=2", "experiment.episodes=60", "experiment.block=20",
       "experiment.final_window=20", "experiment.max_steps=300", "output.episodes=true"});
  variants.erase(std::remove_if(variants.begin(), variants.end(),
                                [](const scenario::Scenario& v) { return v.learning.algorithm != "q"; }),
                 variants.end());
  REQUIRE(variants.size() == 1);
  const experiment::ExperimentResult result = run(variants, dir.path() / "out", 2);
  std::istringstream lines(read(dir.path() / "out" / "episodes.csv"));
  std::string line;
  std::getline(lines, line);
  const std::size_t columns = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
  double reached = 0.0;
  double last_window = 0.0;
  double capped = 0.0;
  for (; std::getline(lines, line);) {
    std::vector<std::string> fields;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
    if (line.back() == ',') fields.emplace_back();  // getline leaves out the empty field after a last comma
    REQUIRE(fields.size() == columns);
    const bool goal = fields[8] == "1";
    reached += goal ? 1.0 : 0.0;
    capped += std::stoll(fields[3]) == 300 && !goal ? 1.0 : 0.0;
    if (std::stoll(fields[2]) >= 40) last_window += goal ? 1.0 : 0.0;
  }
  INFO("reached " << reached << " capped " << capped);
  CHECK(reached > 0.0);
  CHECK(capped > 0.0);
  CHECK(reached + capped == 120.0);  // every episode either reached the goal or ended at the cap
  const nlohmann::json summary = nlohmann::json::parse(read(dir.path() / "out" / "summary.json"));
  const auto& v = summary["variants"][0];
  double curve = 0.0;
  for (const auto& block : v["curve"]) curve += block["reached_goal"].get<double>() * 20.0 * 2.0;
  CHECK(curve == Approx(reached));
  CHECK(v["final"]["reached_goal"].get<double>() == Approx(last_window / 40.0));
  CHECK(v["max_steps"] == 300);
  char percent[16];
  std::snprintf(percent, sizeof percent, "%.0f%%", 100.0 * last_window / 40.0);
  CHECK(experiment::summary_table(result).find(percent) != std::string::npos);
}

TEST_CASE("a run on an output folder that another run holds is refused with the holder's pid",
          "[experiment][runner]") {
  test::TempDir dir;
  const auto variants = small_experiment({"experiment.runs=1", "experiment.episodes=20"});
  {
    const core::FolderLock holder(dir.path() / "out");
    CHECK_THROWS_AS(run(variants, dir.path() / "out", 1), core::FolderInUse);
    CHECK_THROWS_WITH(
        run(variants, dir.path() / "out", 1),
        Catch::Contains("is in use by another cfq run (pid " + std::to_string(::getpid()) + ")"));
    // Refused before anything was written: the folder holds the lock file only.
    CHECK_FALSE(experiment::holds_results(dir.path() / "out"));
  }
  // The lock goes with its holder: a lock file left behind (as after kill -9) does not stop the next run.
  CHECK(std::filesystem::exists(dir.path() / "out" / core::folder_lock_name));
  CHECK(run(variants, dir.path() / "out", 1).complete);
}

TEST_CASE("a resumed run removes the temporary files a killed run left", "[experiment][runner]") {
  test::TempDir dir;
  const auto variants = small_experiment({"experiment.runs=2", "experiment.episodes=20"});
  (void)run(variants, dir.path() / "out", 1);
  const auto records = dir.path() / "out" / "runs" / "cfq-16";
  std::ofstream(records / "run-00001.txt.tmp.4242") << "cfq-run 5 half";
  std::ofstream(dir.path() / "out" / "curves.csv.tmp.17") << "half";
  std::ofstream(dir.path() / "out" / "notes.tmp.txt") << "the user's";
  CHECK(run(variants, dir.path() / "out", 1, true).complete);
  CHECK_FALSE(std::filesystem::exists(records / "run-00001.txt.tmp.4242"));
  CHECK_FALSE(std::filesystem::exists(dir.path() / "out" / "curves.csv.tmp.17"));
  CHECK(std::filesystem::exists(dir.path() / "out" / "notes.tmp.txt"));
}

TEST_CASE("a resumed run redoes the first run when its tables, maps or traces were edited or deleted",
          "[experiment][runner]") {
  test::TempDir dir;
  const auto variants = small_experiment({"experiment.runs=2", "experiment.episodes=40"});
  const auto out = dir.path() / "out";
  (void)run(variants, out, 1);
  std::string variant;
  for (const auto& entry : std::filesystem::directory_iterator(out / "tables")) {
    if (std::filesystem::exists(out / "traces" / (entry.path().filename().string() + ".csv"))) {
      variant = entry.path().filename().string();
      break;
    }
  }
  REQUIRE_FALSE(variant.empty());
  const std::string trace = read(out / "traces" / (variant + ".csv"));
  const std::string table = read(out / "tables" / variant / "q.txt");
  std::filesystem::remove(out / "traces" / (variant + ".csv"));
  std::ofstream(out / "tables" / variant / "q.txt", std::ios::app) << "0\n";
  const experiment::ExperimentResult resumed = run(variants, out, 1, true);
  REQUIRE(resumed.warnings.size() == 1);
  CHECK_THAT(resumed.warnings[0], Catch::Contains("is of the first run") && Catch::Contains("run redone"));
  CHECK(resumed.runs_resumed == static_cast<int>(variants.size()) * 2 - 1);
  CHECK(read(out / "traces" / (variant + ".csv")) == trace);
  CHECK(read(out / "tables" / variant / "q.txt") == table);
  // Now as written: a second resume keeps every run.
  CHECK(run(variants, out, 1, true).warnings.empty());
}

TEST_CASE("sweep.csv gives the macro-states each point obtained and the share that reached the goal",
          "[experiment][runner][sweep]") {
  test::TempDir dir;
  const auto variants = experiment::load_scenarios(
      test::source_dir() / "scenarios/house.yaml",
      {"physics.backend=grid", "experiment.runs=1", "experiment.episodes=40", "experiment.final_window=20",
       "experiment.max_steps=2000", "learning.algorithm=cfq", "macro_states={auto: {target: 1}}",
       "sweep={macro_states.auto.target: [5, 30]}"});
  const auto result = run(scenario::select_variants(variants, {"cfq-16"}, "house.yaml"), dir.path(), 1);
  REQUIRE(result.variants.size() == 2);
  std::istringstream csv(read(dir.path() / "sweep.csv"));
  std::string header, line;
  std::getline(csv, header);
  CHECK(header.find(",runs,macro_states,final_steps,final_steps_stderr,reached_goal,") != std::string::npos);
  for (const auto& v : result.variants) {
    REQUIRE(std::getline(csv, line));
    // the variant ("cfq-16,target=5", quoted), the target, runs, then the count obtained
    REQUIRE(line.rfind("\"" + v.scenario.variant + "\",", 0) == 0);
    std::vector<std::string> fields{v.scenario.variant};
    std::istringstream in(line.substr(v.scenario.variant.size() + 3));
    for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
    REQUIRE(fields.size() >= 6);
    CHECK(fields[3] == std::to_string(v.macro_states));
    const double reached = std::stod(fields[6]);
    CHECK(fields[1] == v.scenario.sweep.front().value);
    CHECK(reached >= 0.0);
    CHECK(reached <= 1.0);
  }
  CHECK(result.variants[0].macro_states != result.variants[1].macro_states);
}

TEST_CASE(
    "a learning episode at the step cap keeps its last decisions: incidents.csv and summary.json say "
    "where and under whom",
    "[experiment][runner][stuck]") {
  // CFQ from scratch on the grid house, capped at 60 decisions: most episodes end at the cap (the optimum is
  // 63.6 steps). Each run keeps its latest ten, each with its last 25 decisions and where it ended.
  test::TempDir dir;
  std::vector<scenario::Scenario> variants =
      small_experiment({"experiment.runs=2", "experiment.episodes=30", "experiment.max_steps=60",
                        "experiment.evaluation=3", "output.last_decisions=25"});
  variants.erase(std::remove_if(variants.begin(), variants.end(),
                                [](const scenario::Scenario& v) { return v.learning.algorithm != "cfq"; }),
                 variants.end());
  REQUIRE(variants.size() == 1);
  (void)run(variants, dir.path() / "out", 2);
  const nlohmann::json summary = nlohmann::json::parse(read(dir.path() / "out" / "summary.json"));
  const auto& incidents = summary["variants"][0]["incidents"];
  long long learning = 0, capped = 0;
  for (const auto& i : incidents) {
    learning += i["phase"] == "learning" ? 1 : 0;
    capped += i["truncated"].get<bool>() ? 1 : 0;
    CHECK((i["truncated"].get<bool>() || i["stuck"].get<bool>()));
    if (i["stuck"].get<bool>()) CHECK(i.contains("stuck_mode"));  // CFQ's decision maker: choose, macro, flow
  }
  INFO("incidents " << incidents.size() << ", learning " << learning);
  CHECK(learning == 2 * experiment::IncidentLog::max_kept);
  CHECK(capped > 0);
  // incidents.csv: variant, run, phase, then a trace row per kept decision and one end row per incident.
  std::istringstream lines(read(dir.path() / "out" / "incidents.csv"));
  std::string line;
  std::getline(lines, line);
  CHECK(line.rfind("variant,run,phase,episode,t,x,y", 0) == 0);
  std::map<std::string, int> rows_of;  // per run, phase and episode
  std::map<std::string, int> ends_of;
  for (; std::getline(lines, line);) {
    std::istringstream fields(line);
    std::string variant, run_index, phase, episode;
    std::getline(fields, variant, ',');
    std::getline(fields, run_index, ',');
    std::getline(fields, phase, ',');
    std::getline(fields, episode, ',');
    const std::string key = run_index + "/" + phase + "/" + episode;
    if (line.find(",end,") != std::string::npos) {
      ++ends_of[key];
    } else {
      ++rows_of[key];
    }
  }
  CHECK(rows_of.size() == incidents.size());
  for (const auto& [key, rows] : rows_of) {
    INFO(key);
    CHECK(ends_of[key] == 1);
    CHECK(rows <= 25);
  }
}

TEST_CASE("a run taken from the cache keeps its incidents", "[experiment][runner]") {
  // The grid house's learners with a 200-step cap: early episodes end at the cap, which are incidents.
  // Another output with the same cache takes the runs from it: its summary is the same, incidents included
  // (they were lost before: scenarios/paper/base.yaml, found by tools/dev/same_outputs.sh).
  test::TempDir dir;
  const auto variants =
      small_experiment({"experiment.runs=2", "experiment.episodes=10", "experiment.max_steps=200",
                        "experiment.final_window=10", "experiment.block=5",
                        "output.cache=" + (dir.path() / "cache").string()});
  CHECK(run(variants, dir.path() / "first", 2).runs_resumed == 0);
  CHECK(run(variants, dir.path() / "second", 2).runs_resumed == static_cast<int>(variants.size()) * 2);
  const nlohmann::json first = untimed_summary(dir.path() / "first");
  const nlohmann::json second = untimed_summary(dir.path() / "second");
  std::size_t incidents = 0;
  for (const auto& v : first["variants"]) incidents += v["incidents"].size();
  CHECK(incidents > 0);
  CHECK(first == second);
  CHECK(read(dir.path() / "first" / "incidents.csv") == read(dir.path() / "second" / "incidents.csv"));
}

TEST_CASE("a run of some variants keeps the others' runs in the outputs", "[experiment][runner]") {
  // cfq run --variant cfq-16 --force on a finished output: cfq-16 is run again, the other variants' records
  // are read as they are (issue 34: summary.json, the curves and the report had cfq-16 alone).
  test::TempDir dir;
  const auto variants =
      small_experiment({"experiment.runs=2", "experiment.episodes=30", "experiment.block=10",
                        "experiment.final_window=10", "experiment.reference.optimal=false"});
  (void)run(variants, dir.path(), 2);
  const nlohmann::json whole = untimed_summary(dir.path());
  std::vector<scenario::Scenario> chosen, others;
  std::vector<std::string> order;
  for (const auto& v : variants) {
    order.push_back(v.variant);
    (v.variant == "cfq-16" ? chosen : others).push_back(v);
  }
  experiment::RunnerOptions options;
  options.out = dir.path();
  options.threads = 2;
  options.force = true;
  experiment::ExperimentResult result = experiment::run_experiment(chosen, options);
  REQUIRE(result.complete);
  std::vector<experiment::VariantResult> kept = experiment::kept_variants(others, options);
  REQUIRE(kept.size() == others.size());
  CHECK(kept.front().runs.size() == 2);
  CHECK(kept.front().seconds == 0.0);  // read, not run
  result = experiment::with_kept(std::move(result), std::move(kept), order);
  REQUIRE(result.variants.size() == variants.size());
  for (std::size_t k = 0; k < variants.size(); ++k) CHECK(result.variants[k].scenario.variant == order[k]);
  experiment::write_outputs(result, dir.path());
  CHECK(untimed_summary(dir.path()) == whole);  // the same seeds: cfq-16 runs again to the same records
  // A variant with a run missing is left out, not run.
  std::filesystem::remove(dir.path() / "runs" / "coarse-q-16" / "run-00001.txt");
  kept = experiment::kept_variants(others, options);
  CHECK(kept.size() == others.size() - 1);
  for (const auto& v : kept) CHECK(v.scenario.variant != "coarse-q-16");
  CHECK_FALSE(std::filesystem::exists(dir.path() / "runs" / "coarse-q-16" / "run-00001.txt"));
}

TEST_CASE("a run stopped midway leaves its curves so far in curves.live.csv, a finished one none",
          "[experiment][runner]") {
  test::TempDir dir;
  const auto variants =
      small_experiment({"experiment.runs=3", "experiment.episodes=40", "experiment.block=10",
                        "experiment.final_window=10", "experiment.reference.optimal=false"});
  const std::vector<scenario::Scenario> one{variants[2]};  // cfq-16
  std::atomic<bool> stop{false};
  experiment::RunnerOptions options;
  options.out = dir.path();
  options.threads = 1;
  options.stop = &stop;
  std::string latest;
  // Stopped once a run is done: its four blocks are in the file (written at its end), with the latest block.
  options.on_progress = [&](const experiment::Progress& p) {
    if (p.runs_done >= 1) stop = true;
    if (!p.latest_variant.empty()) latest = p.latest_variant;
  };
  CHECK_FALSE(experiment::run_experiment(one, options).complete);  // its folder lock released with it
  CHECK(latest == "cfq-16");
  const std::string live = read(dir.path() / experiment::live_curves_file);
  CHECK_THAT(live, Catch::StartsWith(experiment::curves_header()));
  CHECK_THAT(live, Catch::Contains("\ncfq-16,0,40,"));
  // Resumed to the end: the final curves.csv begins with the same run's blocks, and the live file is gone.
  options.stop = nullptr;
  options.on_progress = nullptr;
  options.resume = true;
  const experiment::ExperimentResult finished = experiment::run_experiment(one, options);
  REQUIRE(finished.complete);
  experiment::write_outputs(finished, dir.path());
  CHECK_FALSE(std::filesystem::exists(dir.path() / experiment::live_curves_file));
  const std::string curves = read(dir.path() / "curves.csv");
  const std::string run0 = live.substr(0, live.find("\ncfq-16,1,"));
  CHECK(curves.substr(0, run0.size()) == run0);
}
