// Every `auto` of a variant accounted for in one place, each with the reason for its value (issue 33): the
// functions the macro-state learners are built with, the run's own (the time unit, the stuck time, the
// schedules' decays, the flow's margin, as the layout and the schedules resolve them), and the account of
// them all that summary.json, config.yaml and `cfq check` give (docs/algorithms.md, the readings' table).
#pragma once

#include <string>
#include <vector>

#include "cfq/learning/learner.hpp"

namespace cfq::learning {

// learning.cfq.planning resolved for the layout's backend: auto is model where the robot's pose is continuous
// within a cell (BackendTraits::continuous_pose), replay where it is not (R14, docs/algorithms.md).
[[nodiscard]] scenario::MacroPlanning macro_planning(const world::Layout& layout);

// The scenario's macro_states, with an automatic target (`target: auto`) set for the run's length and the
// resolved planning (scenario::automatic_macro_target): what experiment::build_macro_states builds and
// C1-C3's notes cite.
[[nodiscard]] scenario::MacroStatesConfig macro_states_config(const world::Layout& layout);

// learning.cfq.repeat_entry resolved (R12): auto avoids a repeated entry choice with the model (its values
// return to the model's means after each episode, so a loop Table 1's updates broke comes back) and allows it
// with replay.
[[nodiscard]] scenario::RepeatEntry repeat_entry(const world::Layout& layout);

// learning.cfq.macro_timeout resolved per macro-state (R4): the given value for all, or auto, twice the width
// plus height of each one's bounding box (automatic_macro_timeouts).
[[nodiscard]] std::vector<long long> macro_timeouts(const world::Layout& layout,
                                                    const discretisation::MacroStates& macro_states);

// learning.cfq.release_distance resolved (R8), in m: auto is R_TF's depth beside a straight wall plus one
// cell.
[[nodiscard]] double release_distance(const discretisation::Lattice& lattice,
                                      const scenario::LearningConfig& learning);

// A setting as one line: "KEY = VALUE (given GIVEN): REASON", the given part only where it differs
// (config.yaml's closing comment and cfq check).
[[nodiscard]] std::string setting_text(const ResolvedSetting& setting);

// The macro-state target (every learner with macro-states): macro_states.auto.target.
[[nodiscard]] std::vector<ResolvedSetting> macro_state_settings(const AgentContext& context);
// CFQ's (cfq and cfq-online): the macro-state target, planning, repeat_entry, macro_timeout,
// release_distance, and replay where the model plans instead.
[[nodiscard]] std::vector<ResolvedSetting> cfq_settings(const AgentContext& context);

// Every variant's, whatever its learner: learning.time_unit (the backend's), experiment.stuck_time, and for
// a learner that learns, learning.alpha.decay and learning.epsilon.decay (S1); for one built on the exact
// flow on a backend with the robot's extent, learning.flow.margin (F4).
[[nodiscard]] std::vector<ResolvedSetting> run_settings(const Learner& learner, const AgentContext& context);

// A variant's whole account: run_settings, then the learner's own (Learner::settings).
[[nodiscard]] std::vector<ResolvedSetting> resolved_settings(const Learner& learner,
                                                             const AgentContext& context);

}  // namespace cfq::learning
