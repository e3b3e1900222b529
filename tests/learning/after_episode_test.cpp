// What a CFQ agent learns after an episode (R13, R14, or nothing), by hand on two macro-states.
#include <catch2/catch.hpp>

#include <stdexcept>

#include "cfq/learning/after_episode.hpp"

using namespace cfq;
using namespace cfq::learning;

namespace {

MacroTransition transition(int m, int a, double reward, double discount, int next) {
  MacroTransition t;
  t.macro.start(m, a);
  t.macro.reward = reward;
  t.macro.discount = discount;
  t.next_macro_state = next;
  t.next_choices = 0b11;
  return t;
}

// An episode m0 -(a0)-> m1 -(a0)-> goal, each macro action costing 1 with discount 0.5.
void record_path(AfterEpisode& after) {
  after.record(transition(0, 0, -1.0, 0.5, 1));
  after.record(transition(1, 0, -1.0, 0.5, -1));
}

}  // namespace

TEST_CASE("R13: the episode's macro transitions are learnt again, the last first", "[learning][replay]") {
  BackwardReplay replay(1);
  QTable q = QTable::Zero(2, 2);
  record_path(replay);
  replay.learn(q, 0.5);
  // Backwards: Q(m1, a0) = 0 + 0.5 (-1 - 0) = -0.5 first, then Q(m0, a0) = 0 + 0.5 (-1 + 0.5 * max(-0.5, 0)
  // - 0) = -0.5 (the untried a1 still looks best in m1).
  CHECK(q(1, 0) == Approx(-0.5).epsilon(1e-15));
  CHECK(q(0, 0) == Approx(-0.5).epsilon(1e-15));
  CHECK(q(0, 1) == 0.0);
  CHECK(q(1, 1) == 0.0);
  // With replay 1 the episode is gone once replayed: another end with nothing recorded changes nothing.
  replay.learn(q, 0.5);
  CHECK(q(1, 0) == Approx(-0.5).epsilon(1e-15));
  CHECK(q(0, 0) == Approx(-0.5).epsilon(1e-15));
}

TEST_CASE("R13: replay 2 learns the episode before again too, the newest first", "[learning][replay]") {
  BackwardReplay replay(2);
  QTable q = QTable::Zero(2, 2);
  replay.record(transition(1, 1, -2.0, 0.5, -1));  // episode 1: a1 from m1 to the goal
  replay.learn(q, 0.5);
  CHECK(q(1, 1) == Approx(-1.0).epsilon(1e-15));
  replay.record(transition(1, 0, -4.0, 0.5, -1));  // episode 2: a0 from m1 to the goal
  replay.learn(q, 0.5);
  // Episode 2 first: Q(m1, a0) = 0.5 * -4 = -2; then episode 1 again: Q(m1, a1) = -1 + 0.5 (-2 + 1) = -1.5.
  CHECK(q(1, 0) == Approx(-2.0).epsilon(1e-15));
  CHECK(q(1, 1) == Approx(-1.5).epsilon(1e-15));
  // A third end: episode 1 has left the window, episode 2 is replayed once more.
  replay.learn(q, 0.5);
  CHECK(q(1, 0) == Approx(-3.0).epsilon(1e-15));
  CHECK(q(1, 1) == Approx(-1.5).epsilon(1e-15));
}

TEST_CASE("R14: after an episode Q is the macro model's value of every pair seen, whatever alpha",
          "[learning][model]") {
  ModelPlanning planning(2, 2);
  QTable q = QTable::Zero(2, 2);
  record_path(planning);
  planning.record(transition(1, 0, -3.0, 0.5, -1));  // (m1, a0) again, dearer
  planning.learn(q, 0.01);
  // Q(m1, a0) = mean(-1, -3) = -2; Q(m0, a0) = -1 + 0.5 max(Q(m1, .)) = -1 + 0.5 * 0 (a1 untried) = -1.
  CHECK(q(1, 0) == Approx(-2.0).epsilon(1e-12));
  CHECK(q(0, 0) == Approx(-1.0).epsilon(1e-12));
  CHECK(q(0, 1) == 0.0);
  CHECK(q(1, 1) == 0.0);
}

TEST_CASE("Table 1 as written learns nothing after an episode, and planning must be resolved",
          "[learning][replay]") {
  const auto nothing = make_after_episode(scenario::MacroPlanning::replay, 0, 2, 2);
  QTable q = QTable::Zero(2, 2);
  record_path(*nothing);
  nothing->learn(q, 0.5);
  CHECK(q.isZero());
  const auto replay = make_after_episode(scenario::MacroPlanning::replay, 1, 2, 2);
  record_path(*replay);
  replay->learn(q, 0.5);
  CHECK(q(1, 0) == Approx(-0.5).epsilon(1e-15));
  CHECK_THROWS_AS(make_after_episode(scenario::MacroPlanning::automatic, 1, 2, 2), std::invalid_argument);
}
