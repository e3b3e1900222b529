// What the learners of one Q table share (Q-learning on S, Coarse Q and CFQ on M): the table, its alpha and
// epsilon schedules, and the table saved and loaded as q.txt.
#pragma once

#include <filesystem>

#include "cfq/learning/agent.hpp"
#include "cfq/learning/q_table.hpp"
#include "cfq/learning/schedule.hpp"

namespace cfq::learning {

class TabularAgent : public Agent {
 public:
  void save_tables(const std::filesystem::path& dir) const override { save_table(q_, "q", dir / "q.txt"); }
  void load_tables(const std::filesystem::path& dir) override {
    q_ = load_table("q", q_.rows(), q_.cols(), dir / "q.txt");
  }
  [[nodiscard]] const QTable& q() const { return q_; }
  [[nodiscard]] QTable& q() { return q_; }

 protected:
  // A table of zeros (Table 1 starts there: with costs, every untried action looks best).
  TabularAgent(int states, int actions, Schedule alpha, Schedule epsilon)
      : q_(QTable::Zero(states, actions)), alpha_(alpha), epsilon_(epsilon) {}

  QTable q_;
  Schedule alpha_;
  Schedule epsilon_;
};

}  // namespace cfq::learning
