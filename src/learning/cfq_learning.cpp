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
      model_(parameters_.model ? macro_states_->count() : 0, num_macro_actions_) {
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

template <class Env>
EpisodeStats CfqLearning::run(Env& environment, core::Random& random, double alpha, double epsilon,
                              bool learn, long long episode) {
  const world::Layout& layout = environment.layout();
  const world::Observation start = environment.reset(random());
  int s = layout.flow_state(start.cell, start.state);
  int m = macro_states_->of(start.cell);
  MacroAction macro;
  in_flow_ = false;
  int action = -1;  // the action last executed
  // Entering a macro-state, Section 4's mode 1: choose a^macro by the current policy; R3 checks it against
  // the flow at once. If the flow takes over, pi_TF keeps the direction of the motion that made the
  // transition (Definition 1's a_{t-1}) or, as before, a^macro itself (learning.cfq.entry_direction).
  chosen_at_entry_.clear();
  const auto enter = [&](int state, int macro_state, ActionSet choices) {
    // R12: where the same entry chose before in this episode, the choices made there are left out while any
    // other remains; with deterministic moves a repeated choice repeats the whole loop that led back here.
    ActionSet* chosen_before = nullptr;
    if (parameters_.repeat_entry == scenario::RepeatEntry::avoid) {
      const auto key = (static_cast<std::uint64_t>(state) << 8) | static_cast<std::uint64_t>(action + 1);
      chosen_before = &chosen_at_entry_[key];
      if ((choices & ~*chosen_before) != 0) choices &= ~*chosen_before;
    }
    macro.start(macro_state, epsilon_greedy_among(q_, macro_state, epsilon, choices, random));
    if (chosen_before != nullptr) *chosen_before |= ActionSet{1} << macro.action;
    in_flow_ = false;
    mode_ = Mode::choose;
    if (!parameters_.check_entry) return macro.action;
    const bool keep_motion = parameters_.entry_direction == scenario::EntryDirection::motion && action >= 0;
    const int chosen = control(state, macro.action, -1, keep_motion ? action : -1, random);
    if (mode_ == Mode::macro) mode_ = Mode::choose;
    return chosen;
  };
  const ActionSet every_action = all_actions(num_macro_actions_);
  action = enter(s, m, every_action);
  while (true) {
    const world::StepResult step = environment.step(action);
    macro.add(step);
    const int s_next = layout.flow_state(step.observation.cell, step.observation.state);
    if (own_flow_ && learn) {
      std::uint32_t& n = flow_visits_[static_cast<std::size_t>(s) * flow_->num_actions() + action];
      ++n;
      const double flow_alpha =
          parameters_.flow_alpha ? parameters_.flow_alpha->initial *
                                       std::pow(parameters_.flow_alpha->decay, static_cast<double>(episode))
                                 : 1.0 / n;
      own_flow_->update(s, action, step.collided || step.restarted, s_next, flow_alpha,
                        parameters_.flow_gamma);
    }
    if (step.terminated) {
      if (learn) learn_macro(macro, -1, alpha);
      if (learn) learn_from_episode(alpha);
      return environment.outcome();
    }
    const int m_next = macro_states_->of(step.observation.cell);
    const long long timeout = parameters_.macro_timeout[m];
    if (m_next >= 0 && m_next != m) {
      // Table 1, step 5: a macro-state transition ends the macro action. R11: the new one is chosen among the
      // actions that do not turn back on the border, and the update bootstraps from those.
      const ActionSet choices = parameters_.entry_choice == scenario::EntryChoice::forward
                                    ? forward_of(s_next, action)
                                    : every_action;
      if (learn) learn_macro(macro, m_next, alpha, choices);
      m = m_next;
      action = enter(s_next, m, choices);
    } else if (timeout > 0 && macro.steps >= timeout) {
      // R4: a macro action that stays too long in one macro-state ends in place, and any other action may
      // follow (the one that timed out would repeat its loop: the greedy policy learns nothing to leave it).
      if (learn) learn_macro(macro, m, alpha);
      action = enter(s_next, m, every_action & ~(ActionSet{1} << macro.action));
    } else {
      action = control(s_next, macro.action, action, action, random);
    }
    if (step.truncated) {
      if (learn && macro.steps > 0) learn_macro(macro, m, alpha);
      if (learn) learn_from_episode(alpha);
      return environment.outcome();
    }
    s = s_next;
  }
}

void CfqLearning::learn_macro(const MacroAction& macro, int next_macro_state, double alpha,
                              ActionSet next_choices) {
  update_macro(q_, macro, next_macro_state, alpha, next_choices);
  if (!parameters_.model && parameters_.replay == 0) return;
  if (lessons_.empty()) lessons_.emplace_back();
  lessons_.back().push_back({macro, next_macro_state, next_choices});
}

void CfqLearning::learn_from_episode(double alpha) {
  if (lessons_.empty()) return;
  if (parameters_.model) {
    // R14: the model's means replace Table 1's step-size estimates of every pair seen.
    for (const MacroTransition& t : lessons_.back()) model_.add(t);
    lessons_.back().clear();
    model_.plan(q_);
    return;
  }
  if (parameters_.replay == 0) return;
  // R13 (Lin 1992's experience replay): backwards, so that one pass carries the goal's reward along the
  // whole path; the newest episode first. A macro transition depends on where it began, not on the policy
  // that chose it, so Table 1's off-policy update holds for old ones as for new.
  for (auto lesson = lessons_.rbegin(); lesson != lessons_.rend(); ++lesson) {
    for (auto t = lesson->rbegin(); t != lesson->rend(); ++t) {
      update_macro(q_, t->macro, t->next_macro_state, alpha, t->next_choices);
    }
  }
  while (static_cast<int>(lessons_.size()) >= parameters_.replay) lessons_.pop_front();
  lessons_.emplace_back();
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
    return run(env, random, alpha_.at(episode), epsilon_.at(episode), true, episode);
  });
}

EpisodeStats CfqLearning::greedy_episode(world::Environment& environment, core::Random& random) {
  return world::dispatch(environment, [&](auto& env) { return run(env, random, 0.0, 0.0, false, 0); });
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

CfqParameters parameters_of(const AgentContext& context) {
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
  parameters.model = macro_planning(layout) == scenario::MacroPlanning::model;
  // R12 auto: the model's values return to its means after each episode, so a loop that Table 1's updates
  // broke during one episode is there again in the next; with the model the agent avoids repeating a choice.
  parameters.repeat_entry = repeat_entry(layout);
  parameters.release_moves = release_moves(layout);
  if (layout.actions().differential()) steer_macro_actions(layout, parameters);
  return parameters;
}

}  // namespace

Learner cfq_learner() {
  LearnerTraits traits;
  traits.tables_on_macro_states = true;
  traits.needs_precomputed_flow = true;
  traits.acts_in_directions = true;
  return {"cfq", "CFQ-Learning with the flow given before it starts (learning.flow.source)", traits,
          [](const AgentContext& context) -> std::unique_ptr<Agent> {
            if (!context.flow) throw std::invalid_argument("off-line CFQ needs a flow");
            const auto& scenario = context.layout->scenario();
            return std::make_unique<CfqLearning>(context.macro_states, context.flow, parameters_of(context),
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
                                                 parameters_of(context), learning_alpha(scenario),
                                                 learning_epsilon(scenario));
          },
          cfq_settings};
}

}  // namespace cfq::learning
