#include "cfq/learning/cfq_settings.hpp"

#include <catch2/catch.hpp>

#include "cfq/experiment/spaces.hpp"
#include "cfq/learning/cfq_learning.hpp"
#include "cfq/learning/learners.hpp"
#include "cfq/learning/make_agent.hpp"
#include "support/layouts.hpp"

namespace cfq {
namespace {

const learning::ResolvedSetting& setting(const std::vector<learning::ResolvedSetting>& all,
                                         const std::string& key) {
  for (const auto& s : all)
    if (s.key == key) return s;
  FAIL("no setting " << key);
  return all.front();
}

std::vector<learning::ResolvedSetting> settings_of(const std::vector<std::string>& overrides) {
  const auto layout = test::house_layout(overrides);
  return learning::cfq_settings({layout, experiment::build_macro_states(*layout), nullptr});
}

}  // namespace

TEST_CASE("cfq settings: auto resolves by the backend's traits, each with its reason",
          "[learning][settings]") {
  // The grid world: a cell is the pose, so replay (R13) and repeated entries allowed (R12).
  const auto grid = settings_of({"physics.backend=grid"});
  CHECK(setting(grid, "learning.cfq.planning").given == "auto");
  CHECK(setting(grid, "learning.cfq.planning").value == "replay");
  CHECK(setting(grid, "learning.cfq.repeat_entry").value == "allow");
  CHECK(setting(grid, "learning.cfq.replay").value == "1");
  CHECK_FALSE(setting(grid, "learning.cfq.replay").unused);
  // The house's 16 uniform blocks of 25 x 25 cells: R4's timeout is 2 x (25 + 25), and no target to resolve.
  CHECK(setting(grid, "learning.cfq.macro_timeout").value == "100 S steps");
  for (const auto& s : grid) CHECK(s.key != "macro_states.auto.target");
  // R8: R_TF's depth beside a straight wall and a cell, on the house's 0.1 m lattice.
  const auto layout = test::house_layout({"physics.backend=grid"});
  CHECK(setting(grid, "learning.cfq.release_distance").value ==
        std::to_string(learning::release_distance(layout->lattice(), layout->scenario().learning))
                .substr(0, 3) +
            " m");
  // Box2D: a continuous pose, so R14's model, entries not repeated; a replay count set is unused (a warning).
  const auto box2d = settings_of({"physics.backend=box2d", "learning.cfq.replay=4"});
  CHECK(setting(box2d, "learning.cfq.planning").value == "model");
  CHECK(setting(box2d, "learning.cfq.repeat_entry").value == "avoid");
  CHECK(setting(box2d, "learning.cfq.replay").unused);
  CHECK_FALSE(settings_of({"physics.backend=box2d"}).back().unused);  // the default replay is no one's choice
  // Given values stand, said as given.
  const auto given = settings_of({"physics.backend=box2d", "learning.cfq.planning=replay",
                                  "learning.cfq.repeat_entry=avoid", "learning.cfq.macro_timeout=7"});
  CHECK(setting(given, "learning.cfq.planning").value == "replay");
  CHECK(setting(given, "learning.cfq.planning").reason == "as given");
  CHECK(setting(given, "learning.cfq.repeat_entry").value == "avoid");
  CHECK(setting(given, "learning.cfq.macro_timeout").value == "7 S steps");
}

TEST_CASE("cfq settings: a map-derived partition's target follows the run's length and the planning",
          "[learning][settings]") {
  const auto box2d = settings_of({"physics.backend=box2d", "macro_states.uniform=null",
                                  "macro_states.auto={}", "experiment.episodes=300"});
  // One macro-state per 3 episodes with the model: 300 / 3 = 100.
  CHECK(setting(box2d, "macro_states.auto.target").value == "100");
  const auto grid = settings_of({"physics.backend=grid", "macro_states.uniform=null", "macro_states.auto={}",
                                 "experiment.episodes=3000"});
  CHECK(setting(grid, "macro_states.auto.target").value == "125");  // 3,000 / 24
  // The learners report them through their registration: CFQ and Coarse Q, not Q-learning on S.
  CHECK(learning::learner("cfq").settings != nullptr);
  CHECK(learning::learner("coarse-q").settings != nullptr);
  CHECK(learning::learner("q").settings == nullptr);
}

TEST_CASE("run settings: the time unit, the stuck time, the schedules and the flow's margin, resolved",
          "[learning][settings]") {
  const auto run_settings_of = [](const std::string& algorithm, const std::vector<std::string>& overrides) {
    std::vector<std::string> all = overrides;
    all.push_back("learning.algorithm=" + algorithm);
    const auto layout = test::house_layout(all);
    return learning::run_settings(learning::learner(algorithm),
                                  {layout, experiment::build_macro_states(*layout), nullptr});
  };
  // Box2D: a cell's step (0.1 m) over the robot's speed (1 m/s) is the time unit; the schedules are the
  // paper's stretched over the run (S1): 0.9999^(10,000 / 300) = 0.99667 for 300 episodes.
  const auto box2d = run_settings_of("cfq", {"physics.backend=box2d", "experiment.episodes=300"});
  CHECK(setting(box2d, "learning.time_unit").value == "0.1 s");
  CHECK(setting(box2d, "learning.alpha.decay").given == "auto");
  CHECK(setting(box2d, "learning.alpha.decay").value == "0.996672");
  CHECK(setting(box2d, "learning.flow.margin").value == "0.025 m");  // a quarter of the 0.1 m step (F4)
  const auto layout = test::house_layout({"physics.backend=box2d", "experiment.episodes=300"});
  CHECK(setting(box2d, "experiment.stuck_time")
            .value.rfind(std::to_string(layout->stuck_time()).substr(0, 4), 0) == 0);
  // The grid world: the time unit is a step, and one given there is unused (a warning); no flow margin.
  const auto grid = run_settings_of("cfq", {"physics.backend=grid", "learning.time_unit=0.5"});
  CHECK(setting(grid, "learning.time_unit").value == "1 step");
  CHECK(setting(grid, "learning.time_unit").unused);
  for (const auto& s : grid) CHECK(s.key != "learning.flow.margin");
  // A planner learns nothing: no schedules; a decay given as a number stands as given.
  for (const auto& s : run_settings_of("planner", {"physics.backend=box2d"}))
    CHECK(s.key.find("decay") == std::string::npos);
  const auto given = run_settings_of("q", {"physics.backend=grid", "learning.alpha.decay=0.999"});
  CHECK(setting(given, "learning.alpha.decay").value == "0.999");
  CHECK(setting(given, "learning.alpha.decay").reason == "as given");
}

}  // namespace cfq
