// Reading S1: the paper's schedules stretched over the run (learning.alpha.decay, learning.epsilon.decay:
// auto), so that every run ends where the paper's 10,000 episodes do; a number is used as given.
#include <catch2/catch.hpp>

#include <cmath>

#include "cfq/learning/schedule.hpp"

using namespace cfq;
using namespace cfq::learning;

TEST_CASE("S1: at 3,000 episodes the schedules end where the paper's do at 10,000", "[learning][schedule]") {
  scenario::Scenario scenario;
  scenario.experiment.episodes = 3'000;
  // The defaults: the paper's initial values and decays, over the run.
  const Schedule alpha = learning_alpha(scenario);
  const Schedule epsilon = learning_epsilon(scenario);
  CHECK(alpha.at(3'000) == Approx(0.3 * std::pow(0.9999, 10'000)).epsilon(1e-9));
  CHECK(epsilon.at(3'000) == Approx(0.2 * std::pow(0.99975, 10'000)).epsilon(1e-9));
  CHECK(alpha.at(0) == 0.3);
  // At the paper's length the schedule is the paper's own.
  scenario.experiment.episodes = scenario::paper_episodes;
  CHECK(learning_alpha(scenario).at(1'234) == Approx(0.3 * std::pow(0.9999, 1'234)).epsilon(1e-12));
  // A decay given as a number is not stretched.
  scenario.experiment.episodes = 3'000;
  scenario.learning.alpha.over_run = false;
  CHECK(learning_alpha(scenario).at(3'000) == Approx(0.3 * std::pow(0.9999, 3'000)).epsilon(1e-12));
}
