// Coarse Q-learning and CFQ-Learning: hand-computed updates on a corridor, and behaviour on the house.
#include <catch2/catch.hpp>

#include "cfq/experiment/spaces.hpp"
#include "cfq/learning/cfq_learning.hpp"
#include "cfq/learning/coarse_q_learning.hpp"
#include "cfq/learning/flow_learning.hpp"
#include "cfq/learning/make_agent.hpp"
#include "support/layouts.hpp"

using namespace cfq;
using namespace cfq::learning;

namespace {

// Four cells in a row, two macro-states of two cells; start in cell 0, goal in cell 3; gamma 0.5.
const char* const corridor = R"(name: corridor
world: {bounds: [0, 0, 4, 1]}
goal: {rect: [3, 0, 4, 1]}
start: {points: [[0.5, 0.5]]}
physics: {backend: grid}
discretisation: {lattice: square4, cells: [4, 1]}
macro_states: {uniform: [2, 1]}
learning: {gamma: 0.5}
)";

// Q(m0, E) = 1, Q(m1, E) = 2, the rest 0: with epsilon 0 the agent goes east. By hand, Table 1's updates:
//   cells 0 -> 1 -> 2: R_macro = -1 + 0.5 (-1) = -1.5, discount 0.25, bootstrap max Q(m1) = 2:
//     Q(m0, E) = 1 + 0.5 (-1.5 + 0.25 * 2 - 1) = 0
//   cell 2 -> 3, the goal: Q(m1, E) = 2 + 0.5 (-1 - 2) = 0.5 (no bootstrap)
void expect_corridor_updates(Agent& agent, QTable& q, const world::Layout& layout) {
  q(0, 0) = 1.0;
  q(1, 0) = 2.0;
  const auto env = world::make_environment(std::make_shared<const world::Layout>(layout));
  core::Random random(1);
  const EpisodeStats stats = agent.learn_episode(*env, random, 0);
  CHECK(stats.steps == 3);
  CHECK(stats.reached_goal);
  CHECK(q(0, 0) == Approx(0.0).margin(1e-15));
  CHECK(q(1, 0) == Approx(0.5).epsilon(1e-15));
  CHECK(q.sum() == Approx(0.5));
}

// CFQ on the corridor with the flow kept out (every N_TF 100: no state in R_TF), Table 1's arithmetic alone.
struct CorridorCfq {
  std::shared_ptr<const world::Layout> layout;
  std::unique_ptr<CfqLearning> agent;
};

Schedule alpha_half();
Schedule no_exploration();

CorridorCfq corridor_cfq(int replay, std::vector<long long> timeouts,
                         const std::vector<std::string>& overrides = {}, bool model = false) {
  CorridorCfq c;
  c.layout = test::layout_from(corridor, overrides);
  auto flow = std::make_shared<CompulsoryFlow>(c.layout->lattice(), 17.0, scenario::PiTfRule::safe);
  flow->fill(100.0);
  CfqParameters parameters;
  parameters.macro_timeout = std::move(timeouts);
  parameters.release_moves = release_moves(c.layout->lattice(), c.layout->scenario().learning);
  parameters.replay = replay;
  parameters.planning = model ? scenario::MacroPlanning::model : scenario::MacroPlanning::replay;
  c.agent = std::make_unique<CfqLearning>(experiment::build_macro_states(*c.layout), flow, parameters,
                                          alpha_half(), no_exploration());
  return c;
}

// One learning episode of the corridor from Q(m0, E) = 1 and Q(m1, E) = 2, every other value `others`: the
// agent heads east and reaches the goal in 3 steps.
EpisodeStats east_episode(const CorridorCfq& c, world::Environment& env, core::Random& random,
                          double others = 0.0) {
  c.agent->q().setConstant(others);
  c.agent->q()(0, 0) = 1.0;
  c.agent->q()(1, 0) = 2.0;
  return c.agent->learn_episode(env, random, 0);
}

Schedule alpha_half() {
  return Schedule("alpha", 0.5, 1.0, false);
}
Schedule no_exploration() {
  return Schedule("epsilon", 0.0, 1.0, true);
}

}  // namespace

TEST_CASE("Coarse Q-learning: exact arithmetic of the macro update", "[learning][coarse_q]") {
  const auto layout = test::layout_from(corridor);
  CoarseQLearning agent(experiment::build_macro_states(*layout), 4, alpha_half(), no_exploration());
  expect_corridor_updates(agent, agent.q(), *layout);
}

TEST_CASE("CFQ-Learning: exact arithmetic of Table 1 where the flow stays out", "[learning][cfq]") {
  const CorridorCfq c = corridor_cfq(0, {0, 0});  // replay 0: Table 1 as written
  expect_corridor_updates(*c.agent, c.agent->q(), *c.layout);
  CHECK(c.agent->flow_decisions() == 0);
}

TEST_CASE("CFQ-Learning: R1 zeroes Q once and not at every episode", "[learning][cfq]") {
  // Two corridor episodes east with replay 0, the untried actions at -10 (so that the agent goes east again
  // and R11's max bootstraps from Q(., E)). The first leaves Q(m0, E) = 0 and Q(m1, E) = 0.5 (Table 1's test
  // above); the second goes on from them, where a reset would start again from 0:
  //   Q(m0, E) = 0 + 0.5 (-1.5 + 0.25 * 0.5 - 0) = -0.6875, Q(m1, E) = 0.5 + 0.5 (-1 - 0.5) = -0.25.
  const CorridorCfq c = corridor_cfq(0, {0, 0});
  const auto env = world::make_environment(c.layout);
  core::Random random(1);
  CHECK(east_episode(c, *env, random, -10.0).steps == 3);
  CHECK(c.agent->q()(0, 0) == Approx(0.0).margin(1e-15));
  CHECK(c.agent->q()(1, 0) == Approx(0.5).epsilon(1e-15));
  CHECK(c.agent->learn_episode(*env, random, 1).steps == 3);
  CHECK(c.agent->q()(0, 0) == Approx(-0.6875).epsilon(1e-15));
  CHECK(c.agent->q()(1, 0) == Approx(-0.25).epsilon(1e-15));
  CHECK(c.agent->q()(0, 1) == -10.0);
}

TEST_CASE("CFQ-Learning: R6 bootstraps the running macro action from where it is at the step cap",
          "[learning][cfq]") {
  // A cap of one step: the agent is in cell 1, still in m0, when the episode is truncated. Q(m0, E) is
  // updated bootstrapping from m0 itself (a time limit, not a task end): 1 + 0.5 (-1 + 0.5 * 1 - 1) = 0.25,
  // with R -1, the discount 0.5 and max Q(m0) = Q(m0, E) = 1. A goal would not bootstrap (Table 1's test).
  const CorridorCfq c = corridor_cfq(0, {0, 0}, {"experiment.max_steps=1"});
  const auto env = world::make_environment(c.layout);
  core::Random random(1);
  const EpisodeStats stats = east_episode(c, *env, random, -10.0);
  CHECK(stats.steps == 1);
  CHECK(stats.truncated);
  CHECK(c.agent->q()(0, 0) == Approx(0.25).epsilon(1e-15));
  CHECK(c.agent->q()(1, 0) == 2.0);  // m1 never reached: untouched
}

TEST_CASE("CFQ-Learning: R3 checks the action chosen on entry against the flow", "[learning][cfq]") {
  // The corridor with its exact flow: N and S collide everywhere. The agent goes east and, entering m1, its
  // greedy choice is N (Q(m1, N) = 5). Table 1 as written executes it at once and collides; with R3 the
  // choice passes the flow's test first (N_TF(s, N) = 0), which hands the step to pi_TF.
  for (const bool check_entry : {true, false}) {
    INFO("check_entry " << check_entry);
    const auto layout = test::layout_from(corridor);
    core::Random flow_random(1);
    const auto flow = std::make_shared<const CompulsoryFlow>(make_flow(layout, flow_random));
    CfqParameters parameters;
    parameters.macro_timeout = {0, 0};
    parameters.release_moves = release_moves(layout->lattice(), layout->scenario().learning);
    parameters.check_entry = check_entry;
    CfqLearning agent(experiment::build_macro_states(*layout), flow, parameters, alpha_half(),
                      no_exploration());
    agent.q().setConstant(-10.0);
    agent.q()(0, 0) = 5.0;  // m0: E
    agent.q()(1, 1) = 5.0;  // m1: N (square4: E N W S)
    const auto env = world::make_environment(layout);
    core::Random random(1);
    const EpisodeStats stats = agent.greedy_episode(*env, random);
    if (check_entry) {
      CHECK(stats.reached_goal);
      CHECK(stats.collisions == 0);
    } else {
      // Measured: it pushes north until the cap (the greedy policy learns nothing to leave it).
      CHECK(stats.collisions >= 1);
    }
  }
}

TEST_CASE("CFQ-Learning: R13 learns the episode's macro transitions again, backwards, after it ends",
          "[learning][cfq]") {
  // The corridor episode of Table 1's test above leaves Q(m0, E) = 0 and Q(m1, E) = 0.5. The replay then
  // repeats its two updates, the last one first:
  //   Q(m1, E) = 0.5 + 0.5 (-1 - 0.5) = -0.25 (the goal: no bootstrap);
  //   Q(m0, E) = 0 + 0.5 (-1.5 + 0.25 max{Q(m1, E), Q(m1, N), Q(m1, S)} - 0) = -0.75, the max over R11's
  //   forward choices now 0 (N and S, never tried), where the first pass bootstrapped from Q(m1, E) = 2.
  const CorridorCfq c = corridor_cfq(1, {0, 0});
  CfqLearning& agent = *c.agent;
  const auto env = world::make_environment(c.layout);
  core::Random random(1);
  CHECK(east_episode(c, *env, random).steps == 3);
  CHECK(agent.q()(1, 0) == Approx(-0.25).epsilon(1e-15));
  CHECK(agent.q()(0, 0) == Approx(-0.75).epsilon(1e-15));
  CHECK(agent.q().sum() == Approx(-1.0));
  // A greedy episode learns nothing and replays nothing.
  const QTable before = agent.q();
  agent.greedy_episode(*env, random);
  CHECK(agent.q() == before);
}

TEST_CASE("CFQ-Learning: R14 sets the values of the pairs seen to the macro model's after the episode",
          "[learning][cfq][model]") {
  // The corridor episode of Table 1's test, the untried actions at -10 so that the max bootstraps from
  // Q(m1, E). The model has (m1, E): R -1, the goal; (m0, E): R -1.5, m1 with discount 0.25. Its values:
  // Q(m1, E) = -1 and Q(m0, E) = -1.5 + 0.25 (-1) = -1.75, whatever Table 1's updates left during the
  // episode.
  const CorridorCfq c = corridor_cfq(1, {0, 0}, {}, true);
  CfqLearning& agent = *c.agent;
  const auto env = world::make_environment(c.layout);
  core::Random random(1);
  CHECK(east_episode(c, *env, random, -10.0).steps == 3);
  CHECK(agent.q()(1, 0) == Approx(-1.0).epsilon(1e-12));
  CHECK(agent.q()(0, 0) == Approx(-1.75).epsilon(1e-12));
  CHECK(agent.q()(0, 1) == -10.0);
  // The same episode again adds the same samples: the means, and so the values, stay.
  agent.learn_episode(*env, random, 1);
  CHECK(agent.q()(1, 0) == Approx(-1.0).epsilon(1e-12));
  CHECK(agent.q()(0, 0) == Approx(-1.75).epsilon(1e-12));
}

TEST_CASE("learning.cfq.planning: auto is the model where the pose is continuous, replay on the grid",
          "[learning][cfq][model]") {
  CHECK(macro_planning(*test::layout_from(corridor)) == scenario::MacroPlanning::replay);
  CHECK(macro_planning(*test::layout_from(corridor, {"physics.backend=box2d"})) ==
        scenario::MacroPlanning::model);
  CHECK(macro_planning(*test::layout_from(corridor, {"learning.cfq.planning=model"})) ==
        scenario::MacroPlanning::model);
  CHECK(macro_planning(
            *test::layout_from(corridor, {"physics.backend=box2d", "learning.cfq.planning=replay"})) ==
        scenario::MacroPlanning::replay);
  // The automatic target follows: one macro-state per 3 episodes with the model, per 24 with replay.
  std::string derived = corridor;
  const std::string uniform = "macro_states: {uniform: [2, 1]}";
  derived.replace(derived.find(uniform), uniform.size(),
                  "macro_states: {auto: {}}\nexperiment: {episodes: 300}");
  const auto target_of = [&](const std::vector<std::string>& overrides) {
    return macro_states_config(*test::layout_from(derived, overrides)).auto_target;
  };
  // R12's auto follows the planning: avoid with the model, allow with replay.
  const auto resolved = [](const std::vector<std::string>& overrides) {
    const auto layout = test::layout_from(corridor, overrides);
    core::Random random(1);
    const auto flow = std::make_shared<const CompulsoryFlow>(make_flow(layout, random));
    return cfq_parameters({layout, experiment::build_macro_states(*layout), flow});
  };
  CHECK(resolved({}).planning == scenario::MacroPlanning::replay);
  CHECK(resolved({}).repeat_entry == scenario::RepeatEntry::allow);
  CHECK(resolved({"physics.backend=box2d"}).planning == scenario::MacroPlanning::model);
  CHECK(resolved({"physics.backend=box2d"}).repeat_entry == scenario::RepeatEntry::avoid);
  CHECK(resolved({"physics.backend=box2d", "learning.cfq.repeat_entry=allow"}).repeat_entry ==
        scenario::RepeatEntry::allow);
  CHECK(resolved({"learning.cfq.planning=model"}).repeat_entry == scenario::RepeatEntry::avoid);
  CHECK(target_of({}) == 12);
  CHECK(target_of({"physics.backend=box2d"}) == 100);
}

TEST_CASE("CfqParameters start at the scenario's defaults, resolved as on the grid world",
          "[learning][cfq]") {
  // One set of defaults (issue 33): a CfqParameters built by hand is the default scenario's agent on the grid
  // world in every setting that is not the map's (timeouts and release moves follow the lattice).
  const auto layout = test::layout_from(R"(name: defaults
world: {bounds: [0, 0, 4, 1]}
goal: {rect: [3, 0, 4, 1]}
physics: {backend: grid}
discretisation: {lattice: square8, cells: [4, 1]}
macro_states: {uniform: [2, 1]}
)");
  core::Random random(1);
  const auto flow = std::make_shared<const CompulsoryFlow>(make_flow(layout, random));
  const CfqParameters resolved = cfq_parameters({layout, experiment::build_macro_states(*layout), flow});
  const CfqParameters by_hand;
  CHECK(by_hand.check_entry == resolved.check_entry);
  CHECK(by_hand.flow_only_in_rtf == resolved.flow_only_in_rtf);
  CHECK(by_hand.guard == resolved.guard);
  CHECK(by_hand.release == resolved.release);
  CHECK(by_hand.flow_exit == resolved.flow_exit);
  CHECK(by_hand.entry_direction == resolved.entry_direction);
  CHECK(by_hand.entry_choice == resolved.entry_choice);
  CHECK(by_hand.repeat_entry == resolved.repeat_entry);
  CHECK(by_hand.planning == resolved.planning);
  CHECK(by_hand.replay == resolved.replay);
  CHECK(by_hand.sectors == resolved.sectors);
  CHECK(by_hand.macro_actions == resolved.macro_actions);
  CHECK(by_hand.online == resolved.online);
  CHECK(by_hand.flow_gamma == resolved.flow_gamma);
  REQUIRE(by_hand.flow_alpha.has_value());
  REQUIRE(resolved.flow_alpha.has_value());
  CHECK(by_hand.flow_alpha->initial == resolved.flow_alpha->initial);
  CHECK(by_hand.flow_alpha->decay == resolved.flow_alpha->decay);
  CHECK(resolved.macro_timeout.size() == 2);
  CHECK(resolved.release_moves.size() == 8);
}

TEST_CASE("CFQ-Learning: a macro action that outlasts its timeout is updated in place", "[learning][cfq]") {
  // The agent is pushed west into the border from cell 0 (Q(m0, W) = 1 is greedy): it never leaves m0, so
  // after two steps the timeout ends the macro action: Q(m0, W) = 1 + 0.5 (R + discount * max Q(m0) - 1) with
  // R = -1 + 0.5 (-1) = -1.5, discount 0.25 and max Q(m0) = 1.
  const CorridorCfq c = corridor_cfq(0, {2, 2}, {"experiment.max_steps=2"});
  CfqLearning& agent = *c.agent;
  agent.q()(0, 2) = 1.0;  // square4: E N W S, so W is 2
  const auto env = world::make_environment(c.layout);
  core::Random random(1);
  const EpisodeStats stats = agent.learn_episode(*env, random, 0);
  CHECK(stats.steps == 2);
  CHECK(stats.collisions == 2);
  CHECK(stats.truncated);
  CHECK(agent.q()(0, 2) == Approx(1.0 + 0.5 * (-1.5 + 0.25 * 1.0 - 1.0)));
}

TEST_CASE("after learning on the house, CFQ collides far less than Coarse Q, and its flow acts only in R_TF",
          "[learning][cfq][slow]") {
  const auto layout = test::house_layout({"physics.backend=grid"});
  const auto macro = experiment::build_macro_states(*layout);
  core::Random flow_random(3);
  const auto flow = std::make_shared<const CompulsoryFlow>(make_flow(layout, flow_random));
  const auto collisions_after_learning = [&](Agent& agent) {
    const auto env = world::make_environment(layout);
    core::Random random(21);
    double collisions = 0.0;
    for (int e = 0; e < 1500; ++e) {
      const EpisodeStats stats = agent.learn_episode(*env, random, e);
      if (e >= 1300) collisions += static_cast<double>(stats.collisions) / 200.0;
    }
    return collisions;
  };
  CoarseQLearning coarse(macro, 8, Schedule("alpha", 0.3, 0.9999, false),
                         Schedule("epsilon", 0.2, 0.99975, true));
  CfqParameters parameters;
  parameters.macro_timeout = automatic_macro_timeouts(layout->lattice(), *macro);
  parameters.release_moves = release_moves(layout->lattice(), layout->scenario().learning);
  // R5 as it was, mode 2 ending on leaving R_TF: the flow acts only in R_TF.
  parameters.flow_exit = scenario::FlowExit::region;
  CfqLearning cfq(macro, flow, parameters, Schedule("alpha", 0.3, 0.9999, false),
                  Schedule("epsilon", 0.2, 0.99975, true));
  const double coarse_collisions = collisions_after_learning(coarse);
  const double cfq_collisions = collisions_after_learning(cfq);
  INFO("coarse " << coarse_collisions << " cfq " << cfq_collisions);
  CHECK(coarse_collisions > 10.0);  // measured about 60 per episode
  CHECK(cfq_collisions < 0.1 * coarse_collisions);
  CHECK(cfq.flow_decisions() > 1000);
  CHECK(cfq.flow_decisions_outside_rtf() == 0);

  // Table 1 read literally (R5 off) lets pi_TF act one step before R_TF too.
  parameters.flow_only_in_rtf = false;
  CfqLearning literal(macro, flow, parameters, Schedule("alpha", 0.3, 0.9999, false),
                      Schedule("epsilon", 0.2, 0.99975, true));
  (void)collisions_after_learning(literal);
  CHECK(literal.flow_decisions_outside_rtf() > 0);
}

TEST_CASE("on-line CFQ starts with no flow and learns R_TF from its own collisions", "[learning][cfq]") {
  const auto layout = test::house_layout({"physics.backend=grid", "learning.algorithm=cfq-online"});
  const auto macro = experiment::build_macro_states(*layout);
  const auto agent = make_agent({layout, macro, nullptr});
  auto& online = dynamic_cast<CfqLearning&>(*agent);
  const auto rtf_cells = [&] {
    int count = 0;
    for (int s = 0; s < layout->lattice().num_cells(); ++s) count += online.flow().in_rtf(s) ? 1 : 0;
    return count;
  };
  CHECK(rtf_cells() == 0);
  const auto env = world::make_environment(layout);
  core::Random random(2);
  for (int e = 0; e < 200; ++e) (void)agent->learn_episode(*env, random, e);
  CHECK(rtf_cells() > 100);
  CHECK(online.flow_decisions() > 0);
}

TEST_CASE("on-line CFQ given an earlier task's flow file starts from it and goes on learning it",
          "[learning][cfq][transfer]") {
  // Task 1 learns a flow on-line and saves it, as a run's tables/VARIANT/flow.txt.
  const auto first = test::house_layout({"physics.backend=grid", "learning.algorithm=cfq-online"});
  const auto first_agent = make_agent({first, experiment::build_macro_states(*first), nullptr});
  const auto env = world::make_environment(first);
  core::Random random(2);
  for (int e = 0; e < 200; ++e) (void)first_agent->learn_episode(*env, random, e);
  const test::TempDir dir;
  first_agent->save_tables(dir.path());
  const QTable learnt = dynamic_cast<CfqLearning&>(*first_agent).flow().table();
  // Task 2: another goal, the flow from task 1's file.
  const auto second = test::house_layout({"physics.backend=grid", "learning.algorithm=cfq-online",
                                          "goal.rect=[9.0, 0.1, 9.9, 1.0]", "learning.flow.source=file",
                                          "learning.flow.file=" + (dir.path() / "flow.txt").string()});
  const auto agent = make_agent({second, experiment::build_macro_states(*second), nullptr});
  const auto& online = dynamic_cast<CfqLearning&>(*agent);
  CHECK(online.flow().table() == learnt);  // bit for bit: the file holds shortest round-trip numbers
  const auto second_env = world::make_environment(second);
  for (int e = 0; e < 20; ++e) (void)agent->learn_episode(*second_env, random, e);
  CHECK(online.flow().table() != learnt);  // and it keeps learning
  // From scratch, task 2 starts with no R_TF; from the file, with task 1's.
  int rtf = 0;
  for (int s = 0; s < second->lattice().num_cells(); ++s) rtf += online.flow().in_rtf(s) ? 1 : 0;
  CHECK(rtf > 100);
}

TEST_CASE("R7: outside R_TF the guard keeps CFQ off obstacles too small to make an R_TF", "[learning][cfq]") {
  // An open room with isolated pillars one cell wide: beside a pillar only one action in eight collides, so
  // the mean N_TF stays above n_min and the cell is outside R_TF; a macro action aimed at the pillar runs
  // into it unless the guard hands that step to pi_TF.
  const auto layout = test::layout_from(R"(name: pillars
world:
  bounds: [0, 0, 4, 4]
  walls:
    - rect: [1.0, 1.0, 1.1, 1.1]
    - rect: [2.0, 2.5, 2.1, 2.6]
    - rect: [3.0, 1.5, 3.1, 1.6]
    - rect: [1.5, 3.0, 1.6, 3.1]
    - rect: [2.5, 0.6, 2.6, 0.7]
goal: {rect: [0, 3.5, 0.5, 4]}
physics: {backend: grid}
discretisation: {cells: [40, 40]}
macro_states: {uniform: [2, 2]}
)");
  const auto macro = experiment::build_macro_states(*layout);
  core::Random flow_random(3);
  const auto flow = std::make_shared<const CompulsoryFlow>(make_flow(layout, flow_random));
  int pillar_neighbours_outside_rtf = 0;
  const auto& lattice = layout->lattice();
  for (int s = 0; s < lattice.num_cells(); ++s) {
    if (!layout->free_space().is_free(s) || flow->in_rtf(s)) continue;
    for (int a = 0; a < 8; ++a) pillar_neighbours_outside_rtf += flow->n_tf(s, a) < 1.0 ? 1 : 0;
  }
  REQUIRE(pillar_neighbours_outside_rtf > 0);  // the case exists on this map
  const auto collisions = [&](bool guard) {
    CfqParameters parameters;
    parameters.macro_timeout = automatic_macro_timeouts(lattice, *macro);
    parameters.release_moves = release_moves(lattice, layout->scenario().learning);
    parameters.guard = guard;
    CfqLearning cfq(macro, flow, parameters, Schedule("alpha", 0.3, 0.9999, false),
                    Schedule("epsilon", 0.2, 0.99975, true));
    const auto env = world::make_environment(layout);
    core::Random random(5);
    long long total = 0;
    for (int e = 0; e < 600; ++e) total += cfq.learn_episode(*env, random, e).collisions;
    return total;
  };
  const long long guarded = collisions(true);
  const long long unguarded = collisions(false);
  INFO("guarded " << guarded << ", unguarded " << unguarded);
  CHECK(guarded == 0);
  CHECK(unguarded > 0);
}

TEST_CASE("CFQ-Learning: a TurtleBot3 burger learns to cross the house without touching",
          "[learning][cfq][differential]") {
  // The macro actions are directions steered into (v, omega) commands (D1), the flow is over (cell, sector)
  // with conservative primitives (D2). Measured on 2 x 300 episodes: 100 % of the final 50 episodes reached
  // the goal with no contact. One run here, seed fixed: at least 47 of the final 50 (a run whose success
  // rate were 90 % would pass with probability 0.25, at 80 % with 0.001).
  const auto layout = test::house_layout(
      {"robot.preset=turtlebot3_burger", "experiment.max_steps=20000", "learning.algorithm=cfq"});
  core::Random random(3);
  const auto flow = std::make_shared<const CompulsoryFlow>(make_flow(layout, random));
  const auto agent = make_agent({layout, experiment::build_macro_states(*layout), flow});
  const auto env = world::make_environment(layout);
  int successes = 0;
  long long contacts = 0;
  for (int e = 0; e < 300; ++e) {
    const EpisodeStats stats = agent->learn_episode(*env, random, e);
    if (e < 250) continue;
    successes += stats.success();
    contacts += stats.contacts;
  }
  INFO("final 50 episodes: " << successes << " successes, " << contacts << " contacts");
  CHECK(successes >= 47);
}

TEST_CASE("CFQ-Learning: R12 leaves out a choice the same entry made before in the episode",
          "[learning][cfq]") {
  // The corridor's values make a loop: m0 prefers east into m1, m1 prefers west back (its second choice is
  // east, to the goal; R11, which forbids turning back on a border, is off). Entering m1 at cell 2 moving
  // east a second time, R12 (avoid) leaves west out and takes east: 0 -> 1 -> 2 (E, E), 2 -> 1 (W), 1 -> 2
  // (E), 2 -> 3 (E): the goal in 5 steps. Allowed to repeat, the greedy agent goes round until the step cap.
  const auto layout = test::layout_from(corridor, {"experiment.max_steps=40"});
  auto flow = std::make_shared<CompulsoryFlow>(layout->lattice(), 17.0, scenario::PiTfRule::safe);
  flow->fill(100.0);  // no state in R_TF: the macro actions alone
  const auto run_with = [&](scenario::RepeatEntry rule) {
    CfqParameters parameters;
    parameters.macro_timeout = {0, 0};
    parameters.release_moves = release_moves(layout->lattice(), layout->scenario().learning);
    parameters.replay = 0;
    parameters.repeat_entry = rule;
    parameters.entry_choice = scenario::EntryChoice::any;  // R11 off: turning back on a border is a choice
    CfqLearning agent(experiment::build_macro_states(*layout), flow, parameters, alpha_half(),
                      no_exploration());
    agent.q().setZero();
    agent.q()(0, 0) = 1.0;  // m0: east
    agent.q()(1, 2) = 1.0;  // m1: west
    agent.q()(1, 0) = 0.5;  // m1: then east
    const auto env = world::make_environment(layout);
    core::Random random(1);
    return agent.greedy_episode(*env, random);
  };
  const EpisodeStats avoid = run_with(scenario::RepeatEntry::avoid);
  CHECK(avoid.reached_goal);
  CHECK(avoid.steps == 5);
  const EpisodeStats allow = run_with(scenario::RepeatEntry::allow);
  CHECK_FALSE(allow.reached_goal);
  CHECK(allow.steps == 40);
}
