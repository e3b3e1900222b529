// R14's macro model: the means it keeps and the value iteration on them, by hand.
#include <catch2/catch.hpp>

#include "cfq/learning/macro_model.hpp"

using namespace cfq::learning;

namespace {

MacroTransition transition(int m, int a, double reward, double discount, int next, ActionSet choices) {
  MacroTransition t;
  t.macro.start(m, a);
  t.macro.reward = reward;
  t.macro.discount = discount;
  t.next_macro_state = next;
  t.next_choices = choices;
  return t;
}

}  // namespace

TEST_CASE("macro model: Q(m, a) is the mean of Table 1's targets over every transition seen",
          "[learning][model]") {
  // Two macro-states, two actions. (0, 0) ended twice: once in m1 (R -2, discount 0.5), once at the goal
  // (R -1); (1, 0) once at the goal (R -3). (0, 1) and (1, 1) never ended: they keep their values.
  MacroModel model(2, 2);
  model.add(transition(0, 0, -2.0, 0.5, 1, 0b11));
  model.add(transition(0, 0, -1.0, 0.9, -1, 0b11));
  model.add(transition(1, 0, -3.0, 0.8, -1, 0b11));
  CHECK(model.count(0, 0) == 2);
  CHECK(model.count(1, 0) == 1);
  CHECK(model.count(0, 1) == 0);
  QTable q = QTable::Zero(2, 2);
  q(1, 1) = -10.0;
  model.plan(q);
  // Q(1, 0) = -3; Q(0, 0) = (-2 + 0.5 max{Q(1, 0), Q(1, 1)} - 1) / 2 = (-3 - 1.5) / 2 = -2.25.
  CHECK(q(1, 0) == Approx(-3.0).epsilon(1e-12));
  CHECK(q(0, 0) == Approx(-2.25).epsilon(1e-12));
  CHECK(q(0, 1) == 0.0);
  CHECK(q(1, 1) == -10.0);
}

TEST_CASE("macro model: the bootstrap takes the max over the choices R11 left open", "[learning][model]") {
  // (0, 0) ends in m1 where only action 1 may be chosen: Q(1, 1) = -4 counts, Q(1, 0) = 0 does not.
  MacroModel model(2, 2);
  model.add(transition(0, 0, -1.0, 0.5, 1, 0b10));
  QTable q = QTable::Zero(2, 2);
  q(1, 1) = -4.0;
  model.plan(q);
  CHECK(q(0, 0) == Approx(-1.0 + 0.5 * -4.0).epsilon(1e-12));
}

TEST_CASE("macro model: value iteration settles a loop of macro-states to its fixed point",
          "[learning][model]") {
  // (0, 0) -> m1 and (1, 0) -> m0, each R -1 and discount 0.5, and (1, 1) -> the goal with R -5: the fixed
  // point is Q(1, 0) = -1 + 0.5 Q(0, 0), Q(0, 0) = -1 + 0.5 max{Q(1, 0), Q(1, 1)}. With Q(1, 1) = -5 and
  // the loop worth -2 (x = -1 + 0.5 x), Q(0, 0) = Q(1, 0) = -2.
  MacroModel model(2, 2);
  model.add(transition(0, 0, -1.0, 0.5, 1, 0b11));
  model.add(transition(1, 0, -1.0, 0.5, 0, 0b01));
  model.add(transition(1, 1, -5.0, 1.0, -1, 0b11));
  QTable q = QTable::Zero(2, 2);
  q(0, 1) = -100.0;
  const int sweeps = model.plan(q);
  CHECK(sweeps > 1);
  CHECK(sweeps < MacroModel::max_sweeps);
  CHECK(q(0, 0) == Approx(-2.0).epsilon(1e-5));
  CHECK(q(1, 0) == Approx(-2.0).epsilon(1e-5));
  CHECK(q(1, 1) == -5.0);
}
