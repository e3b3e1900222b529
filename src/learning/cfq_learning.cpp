// CFQ-Learning, Table 1 of the paper, with cfq's readings of it. The index (docs/algorithms.md has each with
// its key, the literal rule, its default and a measured effect):
//   R1  Q(m, a) = 0 once, when the agent is built, not at each episode          the constructor
//   R2  pi_TF leaves out actions that collide at once (pi_tf: safe)             compulsory_flow.cpp
//   R3  the entry's choice passes the flow's test; pi_TF keeps the motion       enter
//   R4  a macro action that lasts too long in one macro-state ends there        run: the timeout
//   R5  pi_TF takes control only inside R_TF (Section 4's mode 2)               control
//   R6  at the step cap the macro action bootstraps from where it is            run: truncated
//   R7  outside R_TF, a step that collides at once is pi_TF's                   control
//   R8  a clear straight run releases the macro action (release: gate)          released
//   R9  mode 2 lasts until the release test passes (flow_exit: release)         control
//   R10 pi_TF within 90 degrees of a^macro, on through gates (aimed)            compulsory_flow.cpp
//   R11 a transition chooses among the actions that do not turn back            run: step 5
//   R12 a choice made at an entry is not repeated there in the episode          enter
//   R13 the latest episodes' transitions replayed backwards after each          after_episode.cpp
//   R14 Q value-iterated on the model of every macro transition seen            after_episode.cpp
//   D1  a differential drive's macro actions steer to the lattice's directions  steer_macro_actions
// Every auto among them is resolved in learning/cfq_settings.
#include "cfq/learning/cfq_learning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "cfq/learning/cfq_settings.hpp"
#include "cfq/learning/flow_learning.hpp"
#include "cfq/learning/make_agent.hpp"

#include "cfq/world/dispatch.hpp"

namespace cfq::learning {

std::vector<int> release_moves(const discretisation::Lattice& lattice,
                               const scenario::LearningConfig& learning) {
  // auto (learning/cfq_settings): R_TF's depth beside a straight wall and one cell more, so that a release at
  // a gate takes the robot out of the band or through the gate.
  const double distance = release_distance(lattice, learning);
  std::vector<int> moves;
  const int middle = lattice.index(lattice.cols() / 2, lattice.rows() / 2);
  for (int a = 0; a < lattice.num_actions(); ++a) {
    const int next = lattice.neighbour(middle, a);
    const double length =
        next < 0 ? lattice.step_length() : (lattice.centre(next) - lattice.centre(middle)).norm();
    moves.push_back(std::max(1, static_cast<int>(std::ceil(distance / length - 1e-9))));
  }
  return moves;
}

std::vector<int> release_moves(const world::Layout& layout) {
  const auto& learning = layout.scenario().learning;
  if (!layout.actions().differential()) return release_moves(layout.lattice(), learning);
  const std::vector<int> along_lattice = release_moves(layout.lattice(), learning);
  const int moves = *std::min_element(along_lattice.begin(), along_lattice.end());
  std::vector<int> out;
  for (int a = 0; a < layout.num_actions(); ++a)
    out.push_back(layout.actions().speed(a) != 0.0 ? moves : std::numeric_limits<int>::max());
  return out;
}

std::vector<long long> automatic_macro_timeouts(const discretisation::Lattice& lattice,
                                                const discretisation::MacroStates& macro_states) {
  std::vector<long long> timeouts;
  for (const std::vector<int>& cells : macro_states.cells_of_each()) {
    const discretisation::CellBox box = discretisation::bounding_box(lattice, cells);
    timeouts.push_back(cells.empty() ? 0 : 2LL * (box.cols() + box.rows()));
  }
  return timeouts;
}

CfqLearning::CfqLearning(std::shared_ptr<const discretisation::MacroStates> macro_states,
                         std::shared_ptr<const CompulsoryFlow> flow, std::shared_ptr<CompulsoryFlow> own_flow,
                         CfqParameters parameters, Schedule alpha, Schedule epsilon)
    : TabularAgent(macro_states->count(),
                   parameters.macro_actions > 0 ? parameters.macro_actions : flow->num_actions(), alpha,
                   epsilon),
      macro_states_(std::move(macro_states)),
      flow_(std::move(flow)),
      own_flow_(std::move(own_flow)),
      parameters_(std::move(parameters)),
      num_macro_actions_(static_cast<int>(q_.cols())),
      after_episode_(make_after_episode(parameters_.planning, parameters_.replay, macro_states_->count(),
                                        num_macro_actions_)) {
  if (parameters_.sectors < 1 ||
      static_cast<long long>(macro_states_->table().size()) * parameters_.sectors != flow_->num_states()) {
    throw std::invalid_argument("the flow and the macro-states are over different lattices");
  }
  if (!parameters_.steering.empty() &&
      parameters_.steering.size() != static_cast<std::size_t>(parameters_.sectors) * num_macro_actions_) {
    throw std::invalid_argument("steering needs a command per sector and macro action");
  }
  if (!parameters_.forward_choices.empty() &&
      parameters_.forward_choices.size() != static_cast<std::size_t>(parameters_.sectors)) {
    throw std::invalid_argument("forward_choices needs a set per sector");
  }
  if (parameters_.steering.empty() && num_macro_actions_ != flow_->num_actions()) {
    throw std::invalid_argument("macro actions other than the flow's need steering");
  }
  if (parameters_.macro_timeout.size() != static_cast<std::size_t>(macro_states_->count())) {
    throw std::invalid_argument("macro_timeout needs one value per macro-state");
  }
  if (parameters_.release == scenario::ReleaseRule::gate &&
      parameters_.release_moves.size() != static_cast<std::size_t>(flow_->num_actions())) {
    throw std::invalid_argument("the gate release needs release_moves for every action");
  }
  parameters_.online = own_flow_ != nullptr;
  for (int d = 0; d < flow_->num_actions(); ++d) {
    ActionSet set = 0;
    for (int a = 0; a < flow_->num_actions(); ++a) set |= flow_->compatible(d, a) ? ActionSet{1} << a : 0;
    forward_.push_back(set);
  }
  if (own_flow_) flow_visits_.assign(static_cast<std::size_t>(flow_->num_states()) * flow_->num_actions(), 0);
}

CfqLearning::CfqLearning(std::shared_ptr<const discretisation::MacroStates> macro_states,
                         std::shared_ptr<const CompulsoryFlow> flow, CfqParameters parameters, Schedule alpha,
                         Schedule epsilon)
    : CfqLearning(std::move(macro_states), std::move(flow), nullptr, std::move(parameters), alpha, epsilon) {}

CfqLearning::CfqLearning(std::shared_ptr<const discretisation::MacroStates> macro_states,
                         CompulsoryFlow initial_flow, CfqParameters parameters, Schedule alpha,
                         Schedule epsilon)
    : CfqLearning(std::move(macro_states), std::make_shared<CompulsoryFlow>(std::move(initial_flow)),
                  std::move(parameters), alpha, epsilon, OnlineTag{}) {}

CfqLearning::CfqLearning(std::shared_ptr<const discretisation::MacroStates> macro_states,
                         std::shared_ptr<CompulsoryFlow> own_flow, CfqParameters parameters, Schedule alpha,
                         Schedule epsilon, OnlineTag)
    : CfqLearning(std::move(macro_states), own_flow, own_flow, std::move(parameters), alpha, epsilon) {}

bool CfqLearning::released(int s, int a_macro, int a_compare) const {
  // Table 1: the macro action goes on when it is within 90 degrees of the motion and N_TF(s, a_macro) > min(
  // n_min, mean N_TF(s)). R8 (gate): or when it can go straight on far enough to leave R_TF or cross a gate.
  if (!flow_->compatible(a_macro, a_compare)) return false;
  if (flow_->n_tf(s, a_macro) > std::min(flow_->n_min(), flow_->mean(s))) return true;
  return parameters_.release == scenario::ReleaseRule::gate && !flow_->runs().empty() &&
         flow_->runs().run(s, a_macro) >= parameters_.release_moves[a_macro];
}

int CfqLearning::flow_step(int s, int a_inertia, int a_macro, Mode mode, core::Random& random) {
  mode_ = mode;
  ++flow_decisions_;
  flow_outside_rtf_ += flow_->in_rtf(s) ? 0 : 1;
  return flow_->pi_tf(s, a_inertia, random, a_macro);
}

int CfqLearning::control(int s, int a_macro, int a_compare, int a_inertia, core::Random& random) {
  mode_ = Mode::macro;
  // Below, the macro action is its command in s (a holonomic robot's: itself).
  const int a_command = command(s, a_macro);
  if (a_compare < 0) a_compare = a_command;
  if (a_inertia < 0) a_inertia = a_command;
  if (in_flow_) {
    // Mode 2 (R9): the flow keeps control until the macro action can go on.
    if (!released(s, a_command, a_compare)) return flow_step(s, a_inertia, a_command, Mode::flow, random);
    in_flow_ = false;
    return a_command;
  }
  // R5: outside R_TF the agent is in Section 4's mode 1 (obstacle free): the macro action runs.
  if (parameters_.flow_only_in_rtf && !flow_->in_rtf(s)) {
    // R7: an obstacle too small to pull the mean of N_TF below n_min (a pillar's corner, a wall's end) leaves
    // its neighbours outside R_TF; a macro action into it would collide at once, so the flow takes that step.
    if (!parameters_.guard || flow_->n_tf(s, a_command) >= 1.0) return a_command;
    return flow_step(s, a_inertia, a_command, Mode::guard, random);
  }
  if (released(s, a_command, a_compare)) return a_command;
  // Mode 2 begins: "every time the agent invades the R_TF region" (Section 4).
  in_flow_ = parameters_.flow_exit == scenario::FlowExit::release;
  return flow_step(s, a_inertia, a_command, Mode::flow, random);
}

int CfqLearning::enter(Episode& episode, int s, ActionSet choices, core::Random& random) {
  // R12: where the same entry chose before in this episode, the choices made there are left out while any
  // other remains; with deterministic moves a repeated choice repeats the whole loop that led back here.
  ActionSet* chosen_before = nullptr;
  if (parameters_.repeat_entry == scenario::RepeatEntry::avoid) {
    const auto key = (static_cast<std::uint64_t>(s) << 8) | static_cast<std::uint64_t>(episode.action + 1);
    chosen_before = &chosen_at_entry_[key];
    if ((choices & ~*chosen_before) != 0) choices &= ~*chosen_before;
  }
  // t^macro = t_n, R^macro = 0, a^macro = the action chosen.
  episode.macro.start(episode.m, epsilon_greedy_among(q_, episode.m, episode.epsilon, choices, random));
  if (chosen_before != nullptr) *chosen_before |= ActionSet{1} << episode.macro.action;
  in_flow_ = false;
  mode_ = Mode::choose;
  if (!parameters_.check_entry) return episode.macro.action;
  // R3: Section 4's flow takes over "every time the agent invades the R_TF region", on entry too; pi_TF then
  // keeps the direction of the motion that made the transition (Definition 1's a_{t-1}) or, as first read,
  // a^macro itself (learning.cfq.entry_direction).
  const bool keep_motion =
      parameters_.entry_direction == scenario::EntryDirection::motion && episode.action >= 0;
  const int chosen = control(s, episode.macro.action, -1, keep_motion ? episode.action : -1, random);
  if (mode_ == Mode::macro) mode_ = Mode::choose;
  return chosen;
}

void CfqLearning::end_macro_action(const Episode& episode, int next_macro_state, ActionSet next_choices) {
  update_macro(q_, episode.macro, next_macro_state, episode.alpha, next_choices);
  after_episode_->record({episode.macro, next_macro_state, next_choices});
}

void CfqLearning::learn_flow(const Episode& episode, int s, const world::StepResult& step, int s_next) {
  std::uint32_t& n = flow_visits_[static_cast<std::size_t>(s) * flow_->num_actions() + episode.action];
  ++n;
  const double flow_alpha =
      parameters_.flow_alpha ? parameters_.flow_alpha->initial *
                                   std::pow(parameters_.flow_alpha->decay, static_cast<double>(episode.index))
                             : 1.0 / n;
  own_flow_->update(s, episode.action, step.collided || step.restarted, s_next, flow_alpha,
                    parameters_.flow_gamma);
}

template <class Env>
EpisodeStats CfqLearning::run(Env& environment, core::Random& random, Episode episode) {
  const world::Layout& layout = environment.layout();
  // In the beginning of each episode. Step 1, Q(m, a) = 0, is done once, when the agent is built (R1).
  // Steps 2-3: t^macro = t_0, R^macro = 0; s_t0 = s(x(t_0)) (on a differential drive with its heading
  // sector: the flow's state), m_t0 = m(s_t0).
  const world::Observation start = environment.reset(random());
  int s = layout.flow_state(start.cell, start.state);
  episode.m = macro_states_->of(start.cell);
  in_flow_ = false;
  chosen_at_entry_.clear();
  // Step 4: a_t0 according to the current policy, a^macro = a_t0.
  const ActionSet every_action = all_actions(num_macro_actions_);
  episode.action = enter(episode, s, every_action, random);
  // At any discrete time t_n:
  while (true) {
    // Steps 1-2: a_tn executed during [t_n, t_n+1], its reinforcement integrated from t^macro (Eq. 4), and
    // R^macro += r(s_tn, a_tn).
    const world::StepResult step = environment.step(episode.action);
    episode.macro.add(step);
    // Steps 3-4: x(t_n+1) observed, s_tn+1 = s(x(t_n+1)) and m_tn+1 = m(s_tn+1).
    const int s_next = layout.flow_state(step.observation.cell, step.observation.state);
    const int m_next = macro_states_->of(step.observation.cell);
    if (own_flow_ && episode.learn) learn_flow(episode, s, step, s_next);
    if (step.terminated) {
      // The goal: step 5's update with nothing to bootstrap from, then what comes after the episode.
      if (episode.learn) end_macro_action(episode, -1);
      if (episode.learn) after_episode_->learn(q_, episode.alpha);
      return environment.outcome();
    }
    const long long timeout = parameters_.macro_timeout[episode.m];
    if (m_next >= 0 && m_next != episode.m) {
      // Step 5, "if m_tn+1 != m_tn": Q(m_tn, a^macro) is updated and a new action chosen. R11: among the
      // actions that do not turn back on the border, and the update bootstraps from those.
      const ActionSet choices = parameters_.entry_choice == scenario::EntryChoice::forward
                                    ? forward_of(s_next, episode.action)
                                    : every_action;
      if (episode.learn) end_macro_action(episode, m_next, choices);
      episode.m = m_next;
      episode.action = enter(episode, s_next, choices, random);
    } else if (timeout > 0 && episode.macro.steps >= timeout) {
      // R4: a macro action that stays too long in one macro-state ends in place, and any other action may
      // follow (the one that timed out would repeat its loop: the greedy policy learns nothing to leave it).
      if (episode.learn) end_macro_action(episode, episode.m);
      episode.action = enter(episode, s_next, every_action & ~(ActionSet{1} << episode.macro.action), random);
    } else {
      // Step 5, "else if <a^macro, a_tn> >= 0 and N_TF(s_tn+1, a^macro) > min(N_TF^min, mean N_TF)": a^macro
      // goes on, "else" pi_TF (Section 4's two modes, with R5, R7, R8 and R9).
      episode.action = control(s_next, episode.macro.action, episode.action, episode.action, random);
    }
    if (step.truncated) {
      // R6: at the step cap the running macro action bootstraps from the macro-state it is in.
      if (episode.learn && episode.macro.steps > 0) end_macro_action(episode, episode.m);
      if (episode.learn) after_episode_->learn(q_, episode.alpha);
      return environment.outcome();
    }
    s = s_next;
  }
}

std::string_view CfqLearning::decision_mode() const {
  switch (mode_) {
    case Mode::choose:
      return "choose";
    case Mode::macro:
      return "macro";
    case Mode::flow:
      return "flow";
    case Mode::guard:
      return "guard";
  }
  return {};
}

void CfqLearning::save_tables(const std::filesystem::path& dir) const {
  TabularAgent::save_tables(dir);
  flow_->save(dir / "flow.txt");
  // On-line CFQ's straight runs are learnt too; an off-line flow's come from the map.
  if (own_flow_ && !own_flow_->runs().empty()) own_flow_->runs().save(dir / "runs.txt");
}

void CfqLearning::load_tables(const std::filesystem::path& dir) {
  TabularAgent::load_tables(dir);
  if (!own_flow_) return;
  own_flow_->load_values(dir / "flow.txt");
  if (std::filesystem::exists(dir / "runs.txt")) {
    StraightRuns runs = own_flow_->runs();
    runs.load(dir / "runs.txt");
    own_flow_->set_runs(std::move(runs));
  }
}

EpisodeStats CfqLearning::learn_episode(world::Environment& environment, core::Random& random,
                                        long long episode) {
  return world::dispatch(environment, [&](auto& env) {
    Episode learning;
    learning.alpha = alpha_.at(episode);
    learning.epsilon = epsilon_.at(episode);
    learning.learn = true;
    learning.index = episode;
    return run(env, random, learning);
  });
}

EpisodeStats CfqLearning::greedy_episode(world::Environment& environment, core::Random& random) {
  return world::dispatch(environment, [&](auto& env) { return run(env, random, Episode{}); });
}

namespace {

// D1: a differential drive's macro actions are the lattice's directions; in each sector the command that
// steers towards each, and R11's choices at a border those within 90 degrees of the heading.
//
// A macro action turns the robot in place only when it is more than 135 degrees off: a TurtleBot under Nav2's
// limits (3.2 rad/s^2) takes 0.9 s to start or stop a turn at 2.84 rad/s, and turning while driving on
// keeps it moving. On the house with the burger (2 x 300 episodes), CFQ's time falls from 117 s at the
// RotationShim's 45 degrees to 72 s (planner-ground 55 s); 90 degrees gave 80 s, 180 degrees 71 s but 50 s
// instead of 46 s with instant motors (docs/algorithms.md, D1).
constexpr double rotate_beyond = 3.0 * std::numbers::pi / 4.0;

void steer_macro_actions(const world::Layout& layout, CfqParameters& parameters) {
  const auto& lattice = layout.lattice();
  const auto& headings = layout.headings();
  parameters.sectors = headings.sectors();
  parameters.macro_actions = lattice.num_actions();
  const double half_sector = std::numbers::pi / headings.sectors();
  for (int k = 0; k < headings.sectors(); ++k) {
    const double theta = headings.sector_angle(k);
    ActionSet forward = 0;
    for (int d = 0; d < lattice.num_actions(); ++d) {
      const world::Vec2 direction = lattice.action_direction(d);
      const double error =
          std::remainder(std::atan2(direction.y(), direction.x()) - theta, 2.0 * std::numbers::pi);
      parameters.steering.push_back(layout.actions().steer(error, half_sector + 1e-9, rotate_beyond + 1e-9));
      if (std::abs(error) <= std::numbers::pi / 2.0 + 1e-9) forward |= ActionSet{1} << d;
    }
    parameters.forward_choices.push_back(forward);
  }
}

}  // namespace

CfqParameters cfq_parameters(const AgentContext& context) {
  const world::Layout& layout = *context.layout;
  const auto& learning = layout.scenario().learning;
  CfqParameters parameters;
  parameters.check_entry = learning.cfq.check_entry;
  parameters.flow_only_in_rtf = learning.cfq.flow_only_in_rtf;
  parameters.guard = learning.cfq.guard;
  parameters.macro_timeout = macro_timeouts(layout, *context.macro_states);
  parameters.flow_gamma = learning.flow.gamma;
  parameters.flow_alpha = learning.flow.alpha;
  parameters.release = learning.cfq.release;
  parameters.flow_exit = learning.cfq.flow_exit;
  parameters.entry_direction = learning.cfq.entry_direction;
  parameters.entry_choice = learning.cfq.entry_choice;
  parameters.replay = learning.cfq.replay;
  parameters.planning = macro_planning(layout);
  // R12 auto: the model's values return to its means after each episode, so a loop that Table 1's updates
  // broke during one episode is there again in the next; with the model the agent avoids repeating a choice.
  parameters.repeat_entry = repeat_entry(layout);
  parameters.release_moves = release_moves(layout);
  if (layout.actions().differential()) steer_macro_actions(layout, parameters);
  return parameters;
}

Learner cfq_learner() {
  LearnerTraits traits;
  traits.tables_on_macro_states = true;
  traits.needs_precomputed_flow = true;
  traits.acts_in_directions = true;
  return {"cfq", "CFQ-Learning with the flow given before it starts (learning.flow.source)", traits,
          [](const AgentContext& context) -> std::unique_ptr<Agent> {
            if (!context.flow) throw std::invalid_argument("off-line CFQ needs a flow");
            const auto& scenario = context.layout->scenario();
            return std::make_unique<CfqLearning>(context.macro_states, context.flow, cfq_parameters(context),
                                                 learning_alpha(scenario), learning_epsilon(scenario));
          },
          cfq_settings};
}

Learner cfq_online_learner() {
  LearnerTraits traits;
  traits.tables_on_macro_states = true;  // and learns its flow itself
  traits.acts_in_directions = true;
  return {"cfq-online", "CFQ-Learning that learns the flow from its own collisions (Section 5)", traits,
          [](const AgentContext& context) -> std::unique_ptr<Agent> {
            const auto& scenario = context.layout->scenario();
            return std::make_unique<CfqLearning>(context.macro_states, make_online_flow(*context.layout),
                                                 cfq_parameters(context), learning_alpha(scenario),
                                                 learning_epsilon(scenario));
          },
          cfq_settings};
}

}  // namespace cfq::learning
