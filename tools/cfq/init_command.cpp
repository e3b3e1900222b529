// cfq init MAP.yaml --goal X,Y | --goal-pixel U,V [--preset P] [--out FILE]: a commented starter scenario for
// a user's own map (scenario::plan_starter), checked as cfq check checks it before it is written.
#include <array>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "cfq/core/atomic_file.hpp"
#include "cfq/discretisation/constraints.hpp"
#include "cfq/experiment/load.hpp"
#include "cfq/scenario/error.hpp"
#include "cfq/scenario/starter.hpp"
#include "commands.hpp"

namespace cfq::cli {

namespace {

struct InitOptions {
  std::string map;
  std::string goal;
  std::string goal_pixel;
  std::string preset = "none";
  std::string out;
  bool force = false;
};

// "A,B" as two numbers, or a one-line refusal naming the option.
std::array<double, 2> pair_of(const std::string& text, const std::string& option) {
  std::istringstream in(text);
  std::array<double, 2> values{};
  char comma = 0;
  if (!(in >> values[0] >> comma >> values[1]) || comma != ',' || !(in >> std::ws).eof())
    throw std::invalid_argument(option + " " + text + ": expected two numbers, A,B");
  return values;
}

scenario::StarterRequest request_of(const InitOptions& options) {
  scenario::StarterRequest request;
  request.map = options.map;
  if (!options.goal.empty() && !options.goal_pixel.empty())
    throw std::invalid_argument("give --goal or --goal-pixel, not both");
  if (!options.goal.empty()) {
    const auto [x, y] = pair_of(options.goal, "--goal");
    request.goal = scenario::Vec2(x, y);
  }
  if (!options.goal_pixel.empty()) {
    const auto [u, v] = pair_of(options.goal_pixel, "--goal-pixel");
    request.goal_pixel = std::array<int, 2>{static_cast<int>(u), static_cast<int>(v)};
  }
  for (std::size_t p = 0; p < scenario::robot_preset_names.size(); ++p) {
    if (options.preset == scenario::robot_preset_names[p])
      request.preset = static_cast<scenario::RobotPreset>(p);
  }
  request.out = options.out.empty() ? "scenario-" + request.map.stem().string() + ".yaml" : options.out;
  return request;
}

// The starter checked as a scenario at its own place (the map is named relative to it): every variant's space
// built, as cfq check builds it. Returns what the check found; a refusal is the loader's, naming `out`.
std::vector<experiment::Space> checked(const std::filesystem::path& out, const std::string& yaml) {
  const std::filesystem::path probe = out.parent_path() / ("." + out.filename().string() + ".cfq-init");
  core::write_file_atomically(probe, yaml);
  try {
    std::vector<experiment::Space> spaces = experiment::load_spaces(probe);
    std::filesystem::remove(probe);
    return spaces;
  } catch (const scenario::ScenarioError& e) {
    std::filesystem::remove(probe);
    std::string message = e.what();
    for (std::size_t at = message.find(probe.string()); at != std::string::npos;
         at = message.find(probe.string(), at))
      message.replace(at, probe.string().size(), out.string());
    throw std::invalid_argument("the starter for this map is refused: " + message);
  }
}

int run(const InitOptions& options) {
  const scenario::StarterRequest request = request_of(options);
  const std::filesystem::path out = std::filesystem::absolute(request.out);
  if (std::filesystem::exists(out) && !options.force) {
    std::cerr << "cfq: " << request.out.string() << " exists: --force replaces it\n";
    return 2;
  }
  const scenario::Starter starter = scenario::plan_starter(request);
  const std::vector<experiment::Space> spaces = checked(out, starter.yaml);
  core::write_file_atomically(out, starter.yaml);
  const world::Layout& layout = *spaces.front().layout;
  const auto free = layout.free_space().free_count();
  const auto reach = layout.start_cells().size();
  std::cout << "wrote " << request.out.string() << ": " << starter.cols << " x " << starter.rows
            << " cells of " << starter.cell << " m, the goal at (" << starter.goal.x() << ", "
            << starter.goal.y() << "), " << reach << " of " << free << " free cells can start an episode, "
            << spaces.front().macro_states->count() << " macro-states\n";
  // Far fewer starts than free cells: the goal is in a pocket, or the robot does not fit the passages to it.
  if (static_cast<double>(reach) < 0.5 * static_cast<double>(free))
    std::cerr << "cfq: warning: only " << reach << " of " << free
              << " free cells can reach the goal: is it in a closed room, or are its doors narrower than the "
                 "robot?\n";
  std::cout << "next: cfq check " << request.out.string() << " && cfq run " << request.out.string() << "\n";
  return 0;
}

}  // namespace

Subcommand add_init(CLI::App& app) {
  auto options = std::make_shared<InitOptions>();
  CLI::App* command = app.add_subcommand("init", "Write a starter scenario for a map of your own");
  command->add_option("map", options->map, "the map's YAML descriptor (ROS map_server's)")->required();
  command->add_option("--goal", options->goal, "the goal's centre in metres of the map's frame: X,Y");
  command->add_option("--goal-pixel", options->goal_pixel,
                      "the goal as a pixel of the map's image: U,V (column from the left, row from the top)");
  command
      ->add_option("--preset", options->preset,
                   "the robot: none (a disc), turtlebot3_burger, turtlebot3_waffle_pi")
      ->check(CLI::IsMember({"none", "turtlebot3_burger", "turtlebot3_waffle_pi"}));
  command->add_option("--out", options->out, "the scenario file to write (default: scenario-MAP.yaml here)");
  command->add_flag("--force", options->force, "replace an existing --out");
  return {command, [options](const Context&) { return run(*options); }};
}

}  // namespace cfq::cli
