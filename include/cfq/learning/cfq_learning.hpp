// CFQ-Learning (Section 4, Table 1): Q-learning over macro-states while the compulsory flow takes control
// near obstacles. Where Table 1 is ambiguous or does not work as the text says, cfq reads it as listed in the
// index at the top of src/learning/cfq_learning.cpp (R1-R14, D1) and in docs/algorithms.md's table of
// readings; learning.cfq selects the literal rule where both are kept.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "cfq/discretisation/macro_states.hpp"
#include "cfq/learning/after_episode.hpp"
#include "cfq/learning/compulsory_flow.hpp"
#include "cfq/learning/learner.hpp"
#include "cfq/learning/macro_action.hpp"
#include "cfq/learning/schedule.hpp"
#include "cfq/learning/tabular_agent.hpp"

namespace cfq::learning {

// learning.cfq and learning.flow as a CfqLearning agent uses them, every `auto` resolved for its world
// (cfq_parameters, with learning/cfq_settings). There is one set of defaults, the scenario's: each member
// below starts at scenario::CfqConfig's or FlowConfig's value; where that is `auto`, at its resolution on the
// grid world (planning: replay, so repeat_entry: allow), which a test checks against cfq_parameters.
struct CfqParameters {
  // R3: the action chosen on entry passes the flow's test as well.
  bool check_entry = scenario::CfqConfig{}.check_entry;
  // R5: pi_TF takes control only inside R_TF (Section 4's mode 2).
  bool flow_only_in_rtf = scenario::CfqConfig{}.flow_only_in_rtf;
  // R7: ... except for a macro action that collides at once (N_TF < 1).
  bool guard = scenario::CfqConfig{}.guard;
  // R8: a clear straight run releases too (gate), its length in moves per action (release_moves).
  scenario::ReleaseRule release = scenario::CfqConfig{}.release;
  std::vector<int> release_moves;
  scenario::FlowExit flow_exit = scenario::CfqConfig{}.flow_exit;  // R9: mode 2 lasts until the release
  scenario::EntryDirection entry_direction = scenario::CfqConfig{}.entry_direction;  // R3: what pi_TF keeps
  scenario::EntryChoice entry_choice =
      scenario::CfqConfig{}.entry_choice;  // R11: no turning back on a border
  // R12: avoid, no choice repeated at an entry (resolved: never auto).
  scenario::RepeatEntry repeat_entry = scenario::RepeatEntry::allow;
  // R4: per macro-state, S steps before a macro action ends in place; 0 = never (resolved: automatic_macro_
  // timeouts, or the scenario's number for all).
  std::vector<long long> macro_timeout;
  // After each learning episode (make_after_episode): R13's backward replay of the latest `replay` episodes
  // (0: Table 1 as written), or R14's model (resolved: never auto).
  scenario::MacroPlanning planning = scenario::MacroPlanning::replay;
  int replay = scenario::CfqConfig{}.replay;
  // A differential drive (docs/algorithms.md, D1): the flow is over (cell, orientation sector), `sectors` per
  // cell, its actions the drive's commands; the macro actions are the lattice's directions, each taken in a
  // state by the command steering[sector * directions + direction] (DriveActions::steer), and R11's choices
  // at a border are those within 90 degrees of the robot's heading, forward_choices[sector]. A holonomic
  // robot: one sector, no steering (a macro action is its own S-level action), no forward_choices (R11's by
  // the motion, from the flow's inner products).
  int sectors = 1;
  int macro_actions = 0;  // 0: the flow's actions
  std::vector<int> steering;
  std::vector<ActionSet> forward_choices;
  // On-line CFQ (Section 5): the flow is learnt by Eq. 5 from the agent's own transitions.
  bool online = false;
  double flow_gamma = scenario::FlowConfig{}.gamma;
  std::optional<scenario::ScheduleConfig> flow_alpha = scenario::FlowConfig{}.alpha;  // empty: 1 / n(s, a)
};

// The parameters of a CFQ agent for its context: the scenario's learning.cfq and learning.flow with every
// auto resolved (learning/cfq_settings), and a differential drive's steering (D1).
[[nodiscard]] CfqParameters cfq_parameters(const AgentContext& context);

// R8's threshold per action: the moves of a straight run of learning.cfq.release_distance (auto: R_TF's
// depth beside a straight wall plus one cell), at least one. A differential drive's command moves about a
// cell per decision when it moves forward (hold: until_transition), none when it turns in place: never
// released by a run.
[[nodiscard]] std::vector<int> release_moves(const discretisation::Lattice& lattice,
                                             const scenario::LearningConfig& learning);
[[nodiscard]] std::vector<int> release_moves(const world::Layout& layout);

// R4's automatic timeout: twice the width plus height, in cells, of each macro-state's bounding box: long
// enough to cross it along any wall-following path the flow may take, short enough to end a loop.
[[nodiscard]] std::vector<long long> automatic_macro_timeouts(
    const discretisation::Lattice& lattice, const discretisation::MacroStates& macro_states);

class CfqLearning final : public TabularAgent {
 public:
  // Off-line: the flow is given (computed once per environment, shared by every run).
  CfqLearning(std::shared_ptr<const discretisation::MacroStates> macro_states,
              std::shared_ptr<const CompulsoryFlow> flow, CfqParameters parameters, Schedule alpha,
              Schedule epsilon);
  // On-line: the agent owns its flow (it starts at N_TF^min + online_epsilon everywhere, see
  // make_online_flow).
  CfqLearning(std::shared_ptr<const discretisation::MacroStates> macro_states, CompulsoryFlow initial_flow,
              CfqParameters parameters, Schedule alpha, Schedule epsilon);

  EpisodeStats learn_episode(world::Environment& environment, core::Random& random,
                             long long episode) override;
  EpisodeStats greedy_episode(world::Environment& environment, core::Random& random) override;
  [[nodiscard]] std::string_view name() const override { return parameters_.online ? "cfq-online" : "cfq"; }
  void save_tables(const std::filesystem::path& dir) const override;
  // Loads q.txt; and flow.txt into the on-line agent's own flow (an off-line agent keeps the flow it was
  // given).
  void load_tables(const std::filesystem::path& dir) override;
  [[nodiscard]] std::string_view decision_mode() const override;

  [[nodiscard]] const CompulsoryFlow& flow() const { return *flow_; }
  // The readings as resolved for this agent's world (learning.cfq's auto values decided).
  [[nodiscard]] const CfqParameters& parameters() const { return parameters_; }
  // Decisions taken by pi_TF rather than by the macro action, since construction (how often the flow had
  // control).
  [[nodiscard]] long long flow_decisions() const { return flow_decisions_; }
  [[nodiscard]] long long flow_decisions_outside_rtf() const { return flow_outside_rtf_; }

 private:
  struct OnlineTag {};
  CfqLearning(std::shared_ptr<const discretisation::MacroStates> macro_states,
              std::shared_ptr<CompulsoryFlow> own_flow, CfqParameters parameters, Schedule alpha,
              Schedule epsilon, OnlineTag);
  CfqLearning(std::shared_ptr<const discretisation::MacroStates> macro_states,
              std::shared_ptr<const CompulsoryFlow> flow, std::shared_ptr<CompulsoryFlow> own_flow,
              CfqParameters parameters, Schedule alpha, Schedule epsilon);
  // Table 1's variables of one episode, beside the agent's own.
  struct Episode {
    double alpha = 0.0;
    double epsilon = 0.0;
    bool learn = false;
    long long index = 0;  // 0-based, for the on-line flow's schedule
    MacroAction macro;    // t^macro (as its steps), R^macro, a^macro
    int m = -1;           // m_tn
    int action = -1;      // a_tn, the action last sent to the environment (-1: none yet)
  };
  template <class Env>
  EpisodeStats run(Env& environment, core::Random& random, Episode episode);
  // Table 1's "choose an action according to the current policy and do a^macro = a" on entering macro-state
  // m in flow state s, among `choices` (R11), R12's repeats left out; R3 checks it against the flow at once.
  int enter(Episode& episode, int s, ActionSet choices, core::Random& random);
  // Table 1, step 5's update of Q(m, a^macro) when the macro action ends in next_macro_state (< 0: the goal),
  // bootstrapping from the `next_choices` there; the transition is recorded for after the episode.
  void end_macro_action(const Episode& episode, int next_macro_state, ActionSet next_choices = ~ActionSet{0});
  // On-line CFQ: Eq. 5's update of the flow from the step just taken.
  void learn_flow(const Episode& episode, int s, const world::StepResult& step, int s_next);
  enum class Mode { choose, macro, flow, guard };
  // The S-level action in state s under macro action a_macro (Section 4's modes, Table 1's "else if"):
  // a_compare is the action the release test compares a_macro's command with (the action just executed, or
  // -1: the command itself, on entry), a_inertia the one pi_TF keeps (-1: the command).
  int control(int s, int a_macro, int a_compare, int a_inertia, core::Random& random);
  // The S-level action that takes macro action a_macro in flow state s.
  [[nodiscard]] int command(int s, int a_macro) const {
    return parameters_.steering.empty()
               ? a_macro
               : parameters_.steering[static_cast<std::size_t>(s % parameters_.sectors) * num_macro_actions_ +
                                      a_macro];
  }
  // R11's macro actions that do not turn back, after `action` into flow state s.
  [[nodiscard]] ActionSet forward_of(int s, int action) const {
    return parameters_.forward_choices.empty() ? forward_[action]
                                               : parameters_.forward_choices[s % parameters_.sectors];
  }
  [[nodiscard]] bool released(int s, int a_macro, int a_compare) const;
  int flow_step(int s, int a_inertia, int a_macro, Mode mode, core::Random& random);

  std::shared_ptr<const discretisation::MacroStates> macro_states_;
  std::shared_ptr<const CompulsoryFlow> flow_;
  std::shared_ptr<CompulsoryFlow> own_flow_;  // on-line: the same flow as flow_, which this agent updates
  std::vector<std::uint32_t> flow_visits_;
  CfqParameters parameters_;
  int num_macro_actions_;
  long long flow_decisions_ = 0;
  long long flow_outside_rtf_ = 0;
  Mode mode_ = Mode::choose;        // who chose the last action (decision_mode)
  bool in_flow_ = false;            // mode 2: the flow has control until the release test passes (R9)
  std::vector<ActionSet> forward_;  // per direction of motion, the actions within 90 degrees of it (R11)
  // R12, this episode's choices per entry (cell and direction of motion): the macro actions chosen there.
  std::unordered_map<std::uint64_t, ActionSet> chosen_at_entry_;
  std::unique_ptr<AfterEpisode> after_episode_;  // R13's replay or R14's model, built from planning
};

// learning.algorithm: cfq — off-line CFQ-Learning, the flow given before it starts (learning.flow.source);
// cfq-online — on-line CFQ-Learning, the flow learnt from its own collisions (Section 5).
[[nodiscard]] Learner cfq_learner();
[[nodiscard]] Learner cfq_online_learner();

}  // namespace cfq::learning
