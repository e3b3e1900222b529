#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "cfq/experiment/load.hpp"
#include "cfq/experiment/spaces.hpp"
#include "cfq/learning/flow_learning.hpp"
#include "cfq/learning/learners.hpp"
#include "cfq/learning/make_agent.hpp"
#include "cfq/scenario/loader.hpp"
#include "cfq/world/environment.hpp"
#include "support/temp_dir.hpp"

using namespace cfq;

TEST_CASE("every registered learner has its own name, and the loader accepts exactly those",
          "[learning][registry]") {
  std::set<std::string> names;
  for (const learning::Learner& l : learning::learners()) {
    CHECK(names.insert(std::string(l.name)).second);
    CHECK(!l.summary.empty());
    const auto loaded = experiment::load_scenarios(test::source_dir() / "scenarios/house/base.yaml",
                                                   {"learning.algorithm=" + std::string(l.name)});
    CHECK(loaded.front().learning.algorithm == l.name);
  }
  CHECK(names ==
        std::set<std::string>{"q", "coarse-q", "cfq", "cfq-online", "planner", "planner-ground", "python"});
  CHECK_THROWS_WITH(learning::learner("sarsa"),
                    Catch::Contains("unknown learner 'sarsa' (one of q | coarse-q"));
}

TEST_CASE("the traits say what the layers around a learner need", "[learning][registry]") {
  CHECK(learning::learner("cfq").traits.needs_precomputed_flow);
  CHECK(learning::learner("cfq").traits.tables_on_macro_states);
  CHECK_FALSE(learning::learner("cfq-online").traits.needs_precomputed_flow);
  CHECK(learning::learner("coarse-q").traits.tables_on_macro_states);
  CHECK_FALSE(learning::learner("q").traits.tables_on_macro_states);
  CHECK(learning::learner("python").traits.external);
  CHECK_FALSE(learning::learner("python").traits.writes_tables);
}

TEST_CASE("every built-in learner's factory builds an agent that runs an episode", "[learning][registry]") {
  for (const learning::Learner& l : learning::learners()) {
    if (l.traits.external) continue;
    INFO(l.name);
    auto s = experiment::load_scenarios(test::source_dir() / "scenarios/house/base.yaml",
                                        {"physics.backend=grid", "learning.algorithm=" + std::string(l.name),
                                         "experiment.max_steps=300"})
                 .front();
    const auto layout = std::make_shared<const world::Layout>(s);
    learning::AgentContext context{layout, experiment::build_macro_states(*layout), nullptr};
    if (l.traits.needs_precomputed_flow) {
      context.flow = std::make_shared<const learning::CompulsoryFlow>(
          learning::exact_flow(*layout, s.learning.flow, s.learning.cfq.pi_tf));
    }
    const auto agent = l.make(context);
    const auto environment = world::make_environment(layout);
    core::Random random(5);
    const learning::EpisodeStats stats = agent->learn_episode(*environment, random, 0);
    CHECK(stats.steps > 0);
    CHECK(stats.steps <= 300);
  }
  const learning::Learner& python = learning::learner("python");
  CHECK_THROWS_WITH(python.make({}), Catch::Contains("cfq.run(..., agent=YourAgent)"));
}
