// What a CFQ agent learns once a learning episode has ended, from the macro transitions Table 1's step 5 took
// during it (learning.cfq.planning and learning.cfq.replay; docs/algorithms.md, R13 and R14). Each choice
// owns what it keeps between episodes; CfqLearning only hands it the transitions and the end of each episode.
#pragma once

#include <deque>
#include <memory>
#include <vector>

#include "cfq/learning/macro_action.hpp"
#include "cfq/learning/macro_model.hpp"
#include "cfq/learning/q_table.hpp"
#include "cfq/scenario/config.hpp"

namespace cfq::learning {

class AfterEpisode {
 public:
  virtual ~AfterEpisode() = default;
  // Table 1's step 5 has just learnt this transition (a learning episode's).
  virtual void record(const MacroTransition& transition) = 0;
  // The learning episode has ended: Q learns again from what was recorded.
  virtual void learn(QTable& q, double alpha) = 0;
};

// Table 1 as written (planning: replay, replay: 0): nothing after an episode.
class NothingAfterEpisode final : public AfterEpisode {
 public:
  void record(const MacroTransition&) override {}
  void learn(QTable&, double) override {}
};

// R13 (Lin 1992's experience replay, in its backward form): the macro transitions of the latest `episodes`
// episodes are learnt again by Table 1's step 5 after each, the newest episode first and each backwards, so
// that one pass carries the goal's reward along the whole path.
class BackwardReplay final : public AfterEpisode {
 public:
  explicit BackwardReplay(int episodes);
  void record(const MacroTransition& transition) override;
  void learn(QTable& q, double alpha) override;

 private:
  int episodes_;
  std::deque<std::vector<MacroTransition>> lessons_;  // the newest last
};

// R14 (Dyna with a full model, Sutton 1990): every macro transition so far in the empirical model, and Q
// value-iterated on it after each episode (MacroModel). Step 5's alpha plays no part: the model's means
// replace its step-size estimates.
class ModelPlanning final : public AfterEpisode {
 public:
  ModelPlanning(int macro_states, int actions);
  void record(const MacroTransition& transition) override;
  void learn(QTable& q, double alpha) override;

 private:
  MacroModel model_;
};

// planning (resolved: model or replay) and replay (the episodes R13 replays; 0 = none).
[[nodiscard]] std::unique_ptr<AfterEpisode> make_after_episode(scenario::MacroPlanning planning, int replay,
                                                               int macro_states, int actions);

}  // namespace cfq::learning
