// cfq check FILE [--sample N] [--json]: validation, |S|, |A|, |M| and the discretisation constraints of
// Section 2.2 for each variant. The text report says once what variants share; --json prints one object per
// variant.
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "cfq/discretisation/constraints.hpp"
#include "cfq/discretisation/macro_states.hpp"
#include "cfq/experiment/load.hpp"
#include "cfq/experiment/outputs.hpp"
#include "cfq/learning/learners.hpp"
#include "cfq/learning/make_agent.hpp"
#include "cfq/scenario/loader.hpp"
#include "cfq/world/environment.hpp"
#include "cfq/world/pose_constraints.hpp"
#include "cfq/world/sampling.hpp"
#include "commands.hpp"

namespace cfq::cli {

namespace {

struct CheckOptions {
  ScenarioOptions scenario;
  std::vector<std::string> variants;  // --variant: only these (all when empty)
  long long sample = 0;
  bool json = false;
};

// What cfq check finds for one variant.
struct VariantCheck {
  std::shared_ptr<const world::Layout> layout;
  std::shared_ptr<const discretisation::MacroStates> macro_states;
  discretisation::ConstraintReport report;
  std::optional<world::TransitionSample> sample;

  [[nodiscard]] bool holds() const { return report.all_hold() && (!sample || sample->violations == 0); }
};

// The variant's settings as they resolve (learning/cfq_settings): every auto and what is unused.
std::vector<learning::ResolvedSetting> resolved_settings(const VariantCheck& check) {
  const learning::Learner& learner = learning::learner(check.layout->scenario().learning.algorithm);
  return learning::resolved_settings(learner, {check.layout, check.macro_states, nullptr});
}

VariantCheck check_variant(const experiment::Space& space, long long sample) {
  VariantCheck check;
  check.layout = space.layout;
  check.macro_states = space.macro_states;
  check.report = discretisation::check_constraints(check.layout->lattice(), check.layout->free_space(),
                                                   *check.macro_states);
  // A differential drive's S is over poses, its actions the commands (world/pose_constraints.hpp).
  if (check.layout->actions().differential()) {
    check.report.s = world::check_pose_level(*check.layout);
    check.report.num_actions = check.layout->num_actions();
  }
  if (sample > 0) {
    const auto environment = world::make_environment(check.layout);
    core::Random random(core::derive_seed(check.layout->scenario().seed, "check-sample", 0));
    check.sample = world::sample_transitions(*environment, sample, random);
  }
  return check;
}

std::map<std::string, int> patch_states(const world::Layout& layout) {
  std::map<std::string, int> counts;
  const auto& patches = layout.scenario().world.ground.patches;
  for (const auto& patch : patches) counts[patch.name] = 0;
  for (int cell = 0; cell < layout.lattice().num_cells(); ++cell) {
    const int patch = layout.patch_of_cell(cell);
    if (patch >= 0 && layout.free_space().is_free(cell)) ++counts[patches[patch].name];
  }
  return counts;
}

nlohmann::json level_json(const discretisation::LevelReport& level) {
  const auto verdict = [](const discretisation::ConstraintCheck& c) {
    return nlohmann::json{{"holds", c.holds}, {"summary", c.summary}, {"offenders", c.offenders}};
  };
  return {
      {"states", level.states},  {"free_states", level.free_states}, {"max_neighbours", level.max_neighbours},
      {"C1", verdict(level.c1)}, {"C2", verdict(level.c2)},          {"C3", verdict(level.c3)}};
}

// A differential drive's commands by name (none for a holonomic robot, whose actions are the lattice's).
std::vector<std::string> command_names(const world::Layout& layout) {
  std::vector<std::string> names;
  if (!layout.actions().differential()) return names;
  for (int a = 0; a < layout.num_actions(); ++a) names.push_back(layout.actions().name(a));
  return names;
}

nlohmann::json to_json(const VariantCheck& check) {
  const world::Layout& layout = *check.layout;
  const auto& lattice = layout.lattice();
  nlohmann::json out{{"scenario", layout.scenario().name},
                     {"variant", layout.scenario().variant},
                     {"lattice", discretisation::lattice_name(lattice.kind())},
                     {"cells", {lattice.cols(), lattice.rows()}},
                     {"states", layout.num_states()},
                     {"heading_bins", layout.headings().bins()},
                     {"free_states", layout.free_space().free_count()},
                     {"cut_off_states", layout.cut_off_cells().size()},
                     {"reachable_starts", layout.start_cells().size()},
                     {"goal_states", layout.goal_cells().size()},
                     {"macro_states", check.macro_states->count()},
                     {"actions", layout.num_actions()},
                     {"patch_states", patch_states(layout)},
                     {"constraints", {{"S", level_json(check.report.s)}, {"M", level_json(check.report.m)}}},
                     {"all_hold", check.holds()}};
  if (layout.actions().differential()) out["commands"] = command_names(layout);
  // What does not suit the map, as the text's "advice:" lines say it.
  nlohmann::json advice = nlohmann::json::array();
  for (const std::string& line :
       {world::coarse_cells_note(layout),
        discretisation::partition_advice(learning::macro_states_config(layout), check.report.m.all_hold())}) {
    if (!line.empty()) advice.push_back(line);
  }
  out["advice"] = advice;
  nlohmann::json resolved = nlohmann::json::array();
  for (const learning::ResolvedSetting& r : resolved_settings(check))
    resolved.push_back(
        {{"key", r.key}, {"given", r.given}, {"value", r.value}, {"reason", r.reason}, {"unused", r.unused}});
  out["resolved"] = resolved;
  if (check.sample) {
    out["sample"] = {{"decisions", check.sample->decisions},
                     {"episodes", check.sample->episodes},
                     {"violations", check.sample->violations},
                     {"same_cell", check.sample->same_cell}};
  }
  return out;
}

// |S|: the cells, times the heading bins when the state holds the direction of motion or the orientation.
std::string states_text(const world::Layout& layout) {
  const int cells = layout.lattice().num_cells();
  const discretisation::Headings& headings = layout.headings();
  if (headings.bins() == 1) return std::to_string(cells);
  if (headings.orientation())
    return std::to_string(layout.num_states()) + " = " + std::to_string(cells) + " cells x " +
           std::to_string(headings.sectors()) + " orientation sectors of " +
           experiment::number_field(360.0 / headings.sectors()) + " degrees";
  return std::to_string(layout.num_states()) + " = " + std::to_string(cells) + " cells x " +
         std::to_string(headings.bins()) + " heading bins (" + std::to_string(headings.sectors()) +
         " sectors and at rest; C1-C3 below are for the cells)";
}

// |A|: the lattice's directions, or a differential drive's commands by name.
std::string actions_text(const world::Layout& layout) {
  std::string text = std::to_string(layout.num_actions());
  if (!layout.actions().differential()) return text;
  text += " commands (";
  for (int a = 0; a < layout.num_actions(); ++a) text += (a > 0 ? " " : "") + layout.actions().name(a);
  return text + ")";
}

// The S level of a variant as text: the lattice, its cells and the constraints on them.
std::string s_text(const VariantCheck& check) {
  const world::Layout& layout = *check.layout;
  const auto& lattice = layout.lattice();
  std::ostringstream out;
  out << discretisation::lattice_name(lattice.kind()) << " " << lattice.cols() << " x " << lattice.rows()
      << ": |S| = " << states_text(layout) << " (" << layout.free_space().free_count() << " free, "
      << layout.cut_off_cells().size() << " cut off from the goal and closed), |A| = " << actions_text(layout)
      << ", " << layout.goal_cells().size() << " goal cells, " << layout.start_cells().size()
      << " cells can start an episode\n";
  for (const auto& [name, count] : patch_states(layout))
    out << "  patch " << name << ": " << count << " free cells\n";
  out << discretisation::to_text(check.report.s);
  if (const std::string note = world::coarse_cells_note(layout); !note.empty())
    out << "  advice: " << note << "\n";
  return out.str();
}

std::string m_text(const VariantCheck& check) {
  const std::string note =
      discretisation::target_note(learning::macro_states_config(*check.layout), check.macro_states->count());
  const std::string advice = discretisation::partition_advice(learning::macro_states_config(*check.layout),
                                                              check.report.m.all_hold());
  return "|M| = " + std::to_string(check.macro_states->count()) + (note.empty() ? "" : " (" + note + ")") +
         "\n" + discretisation::to_text(check.report.m) +
         (advice.empty() ? "" : "  advice: " + advice + "\n");
}

std::string resolved_text(const VariantCheck& check) {
  std::string text;
  for (const learning::ResolvedSetting& r : resolved_settings(check))
    text += std::string("  ") + (r.unused ? "unused: " : "resolved: ") + learning::setting_text(r) + "\n";
  return text;
}

void print_sample(const VariantCheck& check) {
  const world::TransitionSample& sample = *check.sample;
  std::cout << "  C2 sampled (" << check.layout->backend().name << ", " << sample.decisions
            << " random decisions, " << sample.episodes
            << " episodes): " << (sample.violations == 0 ? "holds" : "violated") << " (" << sample.violations
            << " transitions to a non-neighbour, " << sample.same_cell
            << " decisions ended in their own cell)\n";
  for (const std::string& example : sample.examples) std::cout << "      " << example << "\n";
}

int run(const CheckOptions& options) {
  bool all_hold = true;
  std::map<std::string, std::string> s_seen;  // text -> the first variant that printed it
  std::map<std::string, std::string> m_seen;
  bool first = true;
  for (const experiment::Space& space :
       experiment::load_spaces(options.scenario.file, options.scenario.overrides, options.variants)) {
    const VariantCheck check = check_variant(space, options.sample);
    all_hold = all_hold && check.holds();
    if (options.json) {
      std::cout << to_json(check).dump() << "\n";
      continue;
    }
    const scenario::Scenario& scenario = check.layout->scenario();
    if (first) std::cout << "scenario " << scenario.name << "\n";
    first = false;
    std::cout << "variant " << scenario.variant << ":\n";
    for (auto [text, seen] : {std::pair{s_text(check), &s_seen}, std::pair{m_text(check), &m_seen}}) {
      const auto [it, inserted] = seen->emplace(text, scenario.variant);
      if (inserted) {
        std::cout << text;
      } else {
        std::cout << (seen == &s_seen ? "S" : "M") << ": as variant " << it->second << "\n";
      }
    }
    std::cout << resolved_text(check);
    if (check.sample) print_sample(check);
  }
  if (!options.json)
    std::cout << (all_hold
                      ? "all constraints hold"
                      : "some constraints are violated: cfq run learns on these states all the same, with "
                        "a warning per violated constraint of the macro-states (--strict refuses them)")
              << "\n";
  return all_hold ? 0 : 1;
}

}  // namespace

Subcommand add_check(CLI::App& app) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* command =
      app.add_subcommand("check", "Validate a scenario and report the discretisation constraints");
  add_scenario_options(*command, options->scenario);
  command->add_option("--variant", options->variants, "only the variant of this name (repeatable)");
  command
      ->add_option("--sample", options->sample, "also drive N random decisions and check C2 in the physics")
      ->check(CLI::NonNegativeNumber);
  command->add_flag("--json", options->json, "print one JSON object per variant instead of the text report");
  return {command, [options](const Context&) { return run(*options); }};
}

}  // namespace cfq::cli
