#include "cfq/learning/after_episode.hpp"

#include <stdexcept>

namespace cfq::learning {

BackwardReplay::BackwardReplay(int episodes) : episodes_(episodes) {
  if (episodes < 1) throw std::invalid_argument("the backward replay needs at least one episode");
}

void BackwardReplay::record(const MacroTransition& transition) {
  if (lessons_.empty()) lessons_.emplace_back();
  lessons_.back().push_back(transition);
}

void BackwardReplay::learn(QTable& q, double alpha) {
  if (lessons_.empty()) return;
  // A macro transition depends on where it began, not on the policy that chose it, so Table 1's off-policy
  // update holds for old ones as for new.
  for (auto lesson = lessons_.rbegin(); lesson != lessons_.rend(); ++lesson) {
    for (auto t = lesson->rbegin(); t != lesson->rend(); ++t) {
      update_macro(q, t->macro, t->next_macro_state, alpha, t->next_choices);
    }
  }
  while (static_cast<int>(lessons_.size()) >= episodes_) lessons_.pop_front();
  lessons_.emplace_back();
}

ModelPlanning::ModelPlanning(int macro_states, int actions) : model_(macro_states, actions) {}

void ModelPlanning::record(const MacroTransition& transition) {
  model_.add(transition);
}

void ModelPlanning::learn(QTable& q, double /*alpha*/) {
  model_.plan(q);
}

std::unique_ptr<AfterEpisode> make_after_episode(scenario::MacroPlanning planning, int replay,
                                                 int macro_states, int actions) {
  switch (planning) {
    case scenario::MacroPlanning::model:
      return std::make_unique<ModelPlanning>(macro_states, actions);
    case scenario::MacroPlanning::replay:
      if (replay == 0) return std::make_unique<NothingAfterEpisode>();
      return std::make_unique<BackwardReplay>(replay);
    case scenario::MacroPlanning::automatic:
      break;
  }
  throw std::invalid_argument("learning.cfq.planning must be resolved before the agent is built");
}

}  // namespace cfq::learning
