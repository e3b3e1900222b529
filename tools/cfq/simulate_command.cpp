// cfq simulate FILE --policy P --episodes N --trace trace.csv [--replay FILE.gif|.mp4]: run a policy and
// write its trajectory, and as a video the way cfq replay draws a run's. P is random, constant:A (always
// action A), or a learnt policy: the tables directory of an output (OUT/tables/VARIANT), replayed greedily.
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cfq/experiment/load.hpp"
#include "cfq/experiment/recording_environment.hpp"
#include "cfq/experiment/request.hpp"
#include "cfq/experiment/scenario_map.hpp"
#include "cfq/learning/flow_learning.hpp"
#include "cfq/learning/learners.hpp"
#include "cfq/learning/make_agent.hpp"
#include "cfq/scenario/loader.hpp"
#include "cfq/scenario/variant_file_name.hpp"
#include "cfq/scenario/variant_selection.hpp"
#include "commands.hpp"
#include "plots.hpp"

namespace cfq::cli {

namespace {

struct SimulateOptions {
  ScenarioOptions scenario;
  std::string variant;
  std::string policy = "random";
  long long episodes = 1;
  std::string trace = "trace.csv";
  std::string replay;  // a video of the episodes (cfq replay's), when given
};

// A folder removed with everything in it when it goes out of scope.
class TemporaryFolder {
 public:
  TemporaryFolder()
      : path_(std::filesystem::temp_directory_path() / ("cfq-replay-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The simulated episodes as the part of an output folder cfq replay reads (docs/results.md): summary.json
// with the one variant's robot, lattice and time unit, maps/VARIANT.csv (cfq map's cells) and
// traces/VARIANT.csv.
void write_replay_folder(const std::filesystem::path& dir,
                         const experiment::RecordingEnvironment& environment, const world::Layout& layout,
                         const discretisation::MacroStates& macro_states) {
  const scenario::Scenario& s = layout.scenario();
  const std::string name = s.variant.empty() ? s.name : s.variant;
  const std::string file = scenario::variant_file_name(name);
  const nlohmann::json variant{
      {"name", name},
      {"backend", s.physics.backend},
      {"robot_radius", s.robot.radius},
      {"lattice_cells", {s.discretisation.cols, s.discretisation.rows}},
      {"traced_episodes", environment.episodes()},
      {"max_steps", s.experiment.max_steps},
      {"backend_traits", {{"continuous_time", layout.backend().traits.continuous_time}}}};
  std::filesystem::create_directories(dir / "maps");
  std::filesystem::create_directories(dir / "traces");
  std::ofstream(dir / "summary.json") << nlohmann::json{{"variants", {variant}}}.dump() << "\n";
  experiment::write_scenario_cells(layout, macro_states, dir / "maps" / (file + ".csv"));
  environment.write_csv(dir / "traces" / (file + ".csv"), macro_states);
}

// The video of the simulated episodes, by replay.py as cfq replay draws a run's (at most its 100 episodes).
int write_replay(const std::string& target, const experiment::RecordingEnvironment& environment,
                 const world::Layout& layout, const discretisation::MacroStates& macro_states) {
  const TemporaryFolder folder;
  write_replay_folder(folder.path(), environment, layout, macro_states);
  const scenario::Scenario& s = layout.scenario();
  const long long episodes = std::min<long long>(environment.episodes(), 100);
  const int status =
      run_python_script("replay.py", {folder.path().string(), s.variant.empty() ? s.name : s.variant, "--out",
                                      target, "--episodes", std::to_string(episodes), "--quiet"});
  if (status == -1) return 3;  // no Python with matplotlib: cfq replay's exit
  if (status == 0)
    std::cout << "wrote " << target << ": " << episodes << " episodes as cfq replay draws them\n";
  return status;
}

// The chosen variant's space, as the front door built it.
experiment::Space chosen_space(const SimulateOptions& options) {
  std::vector<std::string> names;
  if (!options.variant.empty()) names.push_back(options.variant);
  const experiment::LoadedRequest loaded = experiment::load_request(
      {options.scenario.file, options.scenario.overrides, names, std::nullopt, std::nullopt});
  return *loaded.spaces->find(loaded.variants.front());
}

// Episodes of a fixed rule: random or constant:A.
void run_rule(world::Environment& environment, const std::string& rule, long long episodes,
              core::Random& random) {
  int constant = -1;
  if (rule.rfind("constant:", 0) == 0) {
    const std::string number = rule.substr(9);
    const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), constant);
    if (error != std::errc() || end != number.data() + number.size() || constant < 0 ||
        constant >= environment.num_actions()) {
      throw std::invalid_argument("--policy " + rule + ": the action must be in [0, " +
                                  std::to_string(environment.num_actions()) + ")");
    }
  } else if (rule != "random") {
    throw std::invalid_argument("--policy " + rule + ": expected random, constant:A or a tables directory");
  }
  for (long long e = 0; e < episodes; ++e) {
    environment.reset(random());
    while (true) {
      const int action =
          constant >= 0
              ? constant
              : static_cast<int>(random.below(static_cast<std::uint32_t>(environment.num_actions())));
      const world::StepResult step = environment.step(action);
      if (step.terminated || step.truncated) break;
    }
  }
}

// Episodes of a learnt policy: the agent the scenario names, with the tables of `dir`, greedily.
void run_learnt(experiment::RecordingEnvironment& environment,
                const std::shared_ptr<const world::Layout>& layout,
                const std::shared_ptr<const discretisation::MacroStates>& macro_states,
                const std::filesystem::path& dir, long long episodes, core::Random& random) {
  std::shared_ptr<const learning::CompulsoryFlow> flow;
  const auto& learning = layout->scenario().learning;
  if (learning::learner(learning.algorithm).traits.needs_precomputed_flow) {
    learning::CompulsoryFlow loaded =
        learning::CompulsoryFlow::load(dir / "flow.txt", *layout, learning.flow.n_min, learning.cfq.pi_tf);
    loaded.set_runs(learning::model_runs(*layout));  // as make_flow gives every off-line flow
    loaded.set_gate_width(learning::flow_gate_width(*layout));
    flow = std::make_shared<const learning::CompulsoryFlow>(std::move(loaded));
  }
  const auto agent = learning::make_agent({layout, macro_states, flow});
  agent->load_tables(dir);
  environment.set_mode_source([&agent] { return agent->decision_mode(); });
  for (long long e = 0; e < episodes; ++e) (void)agent->greedy_episode(environment, random);
  environment.set_mode_source(nullptr);
}

int run(const SimulateOptions& options) {
  const experiment::Space space = chosen_space(options);
  const auto& layout = space.layout;
  const auto& macro_states = space.macro_states;
  experiment::RecordingEnvironment environment(world::make_environment(layout));
  core::Random random(core::derive_seed(layout->scenario().seed, "simulate", 0));
  if (std::filesystem::is_directory(options.policy)) {
    run_learnt(environment, layout, macro_states, options.policy, options.episodes, random);
  } else {
    run_rule(environment, options.policy, options.episodes, random);
  }
  environment.write_csv(options.trace, *macro_states);
  long long reached = 0;
  long long collisions = 0;
  for (const auto& row : environment.rows()) {
    collisions += row.decision.collided ? 1 : 0;
    reached += row.decision.terminated ? 1 : 0;
  }
  std::cout << "wrote " << options.trace << ": " << environment.episodes() << " episodes, "
            << environment.rows().size() << " decisions, " << reached << " reached the goal, " << collisions
            << " decisions with a collision\n";
  if (options.replay.empty()) return 0;
  return write_replay(options.replay, environment, *layout, *macro_states);
}

}  // namespace

Subcommand add_simulate(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* command =
      app.add_subcommand("simulate", "Run a policy on a scenario and write a trajectory trace");
  add_scenario_options(*command, options->scenario);
  command->add_option("--variant", options->variant, "the variant to simulate (default: the first)");
  command->add_option(
      "--policy", options->policy,
      "random, constant:A (always action A), or a learnt policy's tables directory (OUT/tables/VARIANT)");
  command->add_option("--episodes", options->episodes, "number of episodes")->check(CLI::PositiveNumber);
  command->add_option("--trace", options->trace, "CSV file to write");
  command
      ->add_option("--replay", options->replay,
                   "also a video of the episodes, FILE.gif or FILE.mp4, as cfq replay draws a run's (at most "
                   "100 episodes)")
      ->check(CLI::Validator(
          [](const std::string& file) -> std::string {
            const auto ends = [&](const std::string& tail) {
              return file.size() >= tail.size() &&
                     file.compare(file.size() - tail.size(), tail.size(), tail) == 0;
            };
            return ends(".gif") || ends(".mp4") ? "" : "the file must end in .gif or .mp4";
          },
          "FILE.gif|FILE.mp4", "video"));
  return {command, [options](const Context&) { return run(*options); }};
}

}  // namespace cfq::cli
