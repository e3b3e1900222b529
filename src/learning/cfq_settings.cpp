#include "cfq/learning/cfq_settings.hpp"

#include <algorithm>
#include <optional>

#include "cfq/core/number_text.hpp"
#include "cfq/learning/cfq_learning.hpp"
#include "cfq/learning/flow_learning.hpp"
#include "cfq/learning/flow_model.hpp"
#include "cfq/learning/make_agent.hpp"
#include "cfq/learning/schedule.hpp"

namespace cfq::learning {

namespace {

std::string planning_name(scenario::MacroPlanning p) {
  return std::string(scenario::macro_planning_names[static_cast<std::size_t>(p)]);
}

std::string repeat_entry_name(scenario::RepeatEntry r) {
  return std::string(scenario::repeat_entry_names[static_cast<std::size_t>(r)]);
}

}  // namespace

scenario::MacroPlanning macro_planning(const world::Layout& layout) {
  const scenario::MacroPlanning planning = layout.scenario().learning.cfq.planning;
  if (planning != scenario::MacroPlanning::automatic) return planning;
  return layout.backend().traits.continuous_pose ? scenario::MacroPlanning::model
                                                 : scenario::MacroPlanning::replay;
}

scenario::MacroStatesConfig macro_states_config(const world::Layout& layout) {
  const scenario::Scenario& scenario = layout.scenario();
  scenario::MacroStatesConfig config = scenario.macro_states;
  if (config.auto_target_from_run) {
    config.auto_target = scenario::automatic_macro_target(
        scenario.experiment.episodes, macro_planning(layout) == scenario::MacroPlanning::model);
  }
  return config;
}

scenario::RepeatEntry repeat_entry(const world::Layout& layout) {
  const scenario::RepeatEntry given = layout.scenario().learning.cfq.repeat_entry;
  if (given != scenario::RepeatEntry::automatic) return given;
  return macro_planning(layout) == scenario::MacroPlanning::model ? scenario::RepeatEntry::avoid
                                                                  : scenario::RepeatEntry::allow;
}

double release_distance(const discretisation::Lattice& lattice, const scenario::LearningConfig& learning) {
  if (learning.cfq.release_distance) return *learning.cfq.release_distance;
  return (straight_wall_depth(lattice.kind(), learning.flow) + 1) * lattice.step_length();
}

std::vector<long long> macro_timeouts(const world::Layout& layout,
                                      const discretisation::MacroStates& macro_states) {
  const std::optional<long long>& given = layout.scenario().learning.cfq.macro_timeout;
  if (given) return std::vector<long long>(macro_states.count(), *given);
  return automatic_macro_timeouts(layout.lattice(), macro_states);
}

std::string setting_text(const ResolvedSetting& setting) {
  std::string text = setting.key + " = " + setting.value;
  if (setting.given != setting.value) text += " (given " + setting.given + ")";
  return text + ": " + setting.reason;
}

std::vector<ResolvedSetting> macro_state_settings(const AgentContext& context) {
  const world::Layout& layout = *context.layout;
  const scenario::Scenario& s = layout.scenario();
  // Only a partition derived from the map has a target to resolve.
  if (s.macro_states.kind != scenario::MacroKind::automatic || !s.macro_states.auto_target_from_run)
    return {};
  const bool model = macro_planning(layout) == scenario::MacroPlanning::model;
  const scenario::MacroStatesConfig config = macro_states_config(layout);
  return {{"macro_states.auto.target", "auto", std::to_string(config.auto_target),
           "one macro-state per " +
               std::to_string(model ? scenario::episodes_per_modelled_macro_state
                                    : scenario::episodes_per_macro_state) +
               " episodes of the run's " + std::to_string(s.experiment.episodes) +
               (model ? " (learning.cfq.planning: model)" : "") + ", between " +
               std::to_string(scenario::min_automatic_macro_target) + " and " +
               std::to_string(scenario::max_automatic_macro_target) + "; the floor gave " +
               std::to_string(context.macro_states ? context.macro_states->count() : 0)}};
}

std::vector<ResolvedSetting> cfq_settings(const AgentContext& context) {
  const world::Layout& layout = *context.layout;
  const scenario::CfqConfig& cfq = layout.scenario().learning.cfq;
  std::vector<ResolvedSetting> settings = macro_state_settings(context);
  const scenario::MacroPlanning planning = macro_planning(layout);
  const bool automatic = cfq.planning == scenario::MacroPlanning::automatic;
  settings.push_back({"learning.cfq.planning", planning_name(cfq.planning), planning_name(planning),
                      automatic ? (layout.backend().traits.continuous_pose
                                       ? "auto: the backend's pose is continuous within a cell, so R14's "
                                         "macro model learns from the means of every transition seen"
                                       : "auto: the grid world's pose is a cell, so R13's backward replay")
                                : "as given"});
  const scenario::RepeatEntry entry = repeat_entry(layout);
  settings.push_back({"learning.cfq.repeat_entry", repeat_entry_name(cfq.repeat_entry),
                      repeat_entry_name(entry),
                      cfq.repeat_entry != scenario::RepeatEntry::automatic ? "as given"
                      : planning == scenario::MacroPlanning::model
                          ? "auto: with the model a loop Table 1's updates broke returns each episode (R12)"
                          : "auto: with replay Table 1's updates break a loop for good (R12)"});
  if (context.macro_states) {
    const std::vector<long long> timeouts = macro_timeouts(layout, *context.macro_states);
    const auto [low, high] = std::minmax_element(timeouts.begin(), timeouts.end());
    const std::string range = timeouts.empty() ? "-"
                              : *low == *high  ? std::to_string(*low)
                                               : std::to_string(*low) + "-" + std::to_string(*high);
    settings.push_back({"learning.cfq.macro_timeout",
                        cfq.macro_timeout ? std::to_string(*cfq.macro_timeout) : "auto", range + " S steps",
                        cfq.macro_timeout
                            ? "as given"
                            : "auto: twice the width plus height of each macro-state's bounding box, "
                              "in cells (R4)"});
  }
  const bool gate = cfq.release == scenario::ReleaseRule::gate;
  settings.push_back(
      {"learning.cfq.release_distance",
       cfq.release_distance ? core::number_text(*cfq.release_distance) : "auto",
       core::number_text(release_distance(layout.lattice(), layout.scenario().learning)) + " m",
       !gate                  ? "learning.cfq.release is not gate"
       : cfq.release_distance ? "as given"
                              : "auto: R_TF's depth beside a straight wall plus one cell (R8)",
       cfq.release_distance.has_value() && !gate});
  const int default_replay = scenario::CfqConfig{}.replay;
  const bool replaying = planning == scenario::MacroPlanning::replay;
  settings.push_back({"learning.cfq.replay", std::to_string(cfq.replay),
                      replaying ? std::to_string(cfq.replay) : "unused",
                      replaying ? "R13: the latest episodes' macro transitions learnt again backwards"
                                : "learning.cfq.planning resolves to model, which plans instead",
                      !replaying && cfq.replay != default_replay});
  return settings;
}

namespace {

// learning.alpha.decay or learning.epsilon.decay as S1 resolves it for the run.
ResolvedSetting decay_setting(const std::string& key, const scenario::ScheduleConfig& config,
                              const Schedule& schedule, long long episodes) {
  if (!config.over_run)
    return {key, core::number_text(config.decay), core::number_text(config.decay), "as given"};
  return {key, "auto", core::number_text(schedule.decay()),
          "auto: the paper's " + core::number_text(config.decay) + " per episode stretched over the run's " +
              std::to_string(episodes) + " episodes, " + core::number_text(config.decay) + "^(" +
              std::to_string(scenario::paper_episodes) + " / " + std::to_string(episodes) + ") (S1)"};
}

}  // namespace

std::vector<ResolvedSetting> run_settings(const Learner& learner, const AgentContext& context) {
  const world::Layout& layout = *context.layout;
  const scenario::Scenario& s = layout.scenario();
  const world::BackendTraits& traits = layout.backend().traits;
  std::vector<ResolvedSetting> settings;
  const std::optional<double>& time_unit = s.learning.time_unit;
  const std::string given_unit = time_unit ? core::number_text(*time_unit) : "auto";
  if (traits.continuous_time) {
    settings.push_back(
        {"learning.time_unit", given_unit, core::number_text(layout.time_unit()) + " s",
         time_unit ? "as given" : "auto: a cell's step over the robot's speed, the time to cross a cell"});
  } else {
    settings.push_back({"learning.time_unit", given_unit, "1 step",
                        "the backend's time is its steps: gamma is per step", time_unit.has_value()});
  }
  const std::string unit = traits.continuous_time ? " s" : " steps";
  settings.push_back(
      {"experiment.stuck_time",
       s.experiment.stuck_time ? core::number_text(*s.experiment.stuck_time) : "auto",
       core::number_text(layout.stuck_time()) + unit,
       s.experiment.stuck_time
           ? "as given"
           : "auto: the longest reference time to the goal over the start cells: a robot that got "
             "no nearer in that long is stuck"});
  if (!learner.traits.plans) {
    const long long episodes = s.experiment.episodes;
    settings.push_back(decay_setting("learning.alpha.decay", s.learning.alpha, learning_alpha(s), episodes));
    settings.push_back(
        decay_setting("learning.epsilon.decay", s.learning.epsilon, learning_epsilon(s), episodes));
  }
  if (learner.traits.needs_precomputed_flow && traits.robot_extent) {
    const discretisation::FreeSpace& free_space = layout.free_space();
    double low = 0.0;
    double high = 0.0;
    bool any = false;
    for (int cell = 0; cell < free_space.num_cells(); ++cell) {
      if (!free_space.is_free(cell)) continue;
      const double margin = flow_margin(layout, cell);
      low = any ? std::min(low, margin) : margin;
      high = any ? std::max(high, margin) : margin;
      any = true;
    }
    const std::string range =
        low == high ? core::number_text(low) : core::number_text(low) + "-" + core::number_text(high);
    settings.push_back(
        {"learning.flow.margin", s.learning.flow.margin ? core::number_text(*s.learning.flow.margin) : "auto",
         range + " m",
         s.learning.flow.margin ? "as given"
                                : "auto: a quarter of the lattice step, more on ground of less grip than the "
                                  "floor's (F4)"});
  }
  return settings;
}

std::vector<ResolvedSetting> resolved_settings(const Learner& learner, const AgentContext& context) {
  std::vector<ResolvedSetting> settings = run_settings(learner, context);
  if (learner.settings == nullptr) return settings;
  for (ResolvedSetting& setting : learner.settings(context)) settings.push_back(std::move(setting));
  return settings;
}

}  // namespace cfq::learning
