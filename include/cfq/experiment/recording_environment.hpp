// An environment that forwards to another and records every decision, so that any agent's episodes (a learnt
// policy replayed greedily, a random walk) can be written as a trace.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cfq/discretisation/macro_states.hpp"
#include "cfq/world/environment.hpp"

namespace cfq::experiment {

struct TraceRow {
  long long episode = 0;
  world::Observation before;  // the state in which the action was chosen
  int action = 0;
  bool collided = false;
  double reward = 0.0;
  bool terminated = false;   // the action reached the goal
  bool truncated = false;    // the action was the episode's last, at the step cap
  std::string mode;          // who chose the action (learning::Agent::decision_mode), "" when unknown
  world::Observation after;  // where the action led: written as the episode's end row when it was the last
};

class RecordingEnvironment final : public world::Environment {
 public:
  explicit RecordingEnvironment(std::unique_ptr<world::Environment> inner);

  [[nodiscard]] const std::vector<TraceRow>& rows() const { return rows_; }
  [[nodiscard]] long long episodes() const { return episode_ + 1; }
  // Asked at every step for who chose the action (an agent's decision_mode), recorded in the trace.
  void set_mode_source(std::function<std::string_view()> source) { mode_source_ = std::move(source); }

  // Columns episode, t, x, y, vx, vy, cell, macro_state, patch, action, collided, reward, mode, terminated:
  // a row per decision (the state it was taken in), and after an episode's last decision one end row (action
  // -1, mode "end": where the episode ended; terminated 1 when at the goal, as on the decision that got
  // there). Written atomically.
  void write_csv(const std::filesystem::path& file, const discretisation::MacroStates& macro_states) const;

 protected:
  world::Observation do_reset(core::Random& random) override;
  world::Observation do_reset_at(const world::Vec2& position) override;
  world::StepResult do_step(int action, core::Random& random) override;

 private:
  std::unique_ptr<world::Environment> inner_;
  std::vector<TraceRow> rows_;
  std::function<std::string_view()> mode_source_;
  long long episode_ = -1;
};

}  // namespace cfq::experiment
