// The `cfq._cfq` extension: a thin layer over the library for the Python package in python/cfq
// (docs/python.md). Plain data crosses it: scenarios, one environment's step as a tuple, a vector
// environment's steps as numpy arrays, experiment results as arrays and dicts. The GIL is released around
// every call that runs C++ for long: a vector step, a run, an exact flow, value iteration.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cfq/core/io_error.hpp"
#include "cfq/discretisation/macro_states.hpp"
#include "cfq/experiment/load.hpp"
#include "cfq/experiment/outputs.hpp"
#include "cfq/experiment/runner.hpp"
#include "cfq/learning/flow_learning.hpp"
#include "cfq/learning/learners.hpp"
#include "cfq/learning/make_agent.hpp"
#include "cfq/learning/q_table.hpp"
#include "cfq/learning/value_iteration.hpp"
#include "cfq/scenario/emit.hpp"
#include "cfq/scenario/error.hpp"
#include "cfq/scenario/loader.hpp"
#include "cfq/scenario/variant_selection.hpp"
#include "cfq/world/environment.hpp"
#include "cfq/world/vector_environment.hpp"

namespace py = pybind11;
using namespace cfq;

namespace {

// What a world needs beside its environment: the layout, and the macro-states for "macro" observations.
struct Space {
  std::shared_ptr<const world::Layout> layout;
  std::shared_ptr<const discretisation::MacroStates> macro_states;

  explicit Space(const scenario::Scenario& s)
      : layout(std::make_shared<const world::Layout>(s)),
        macro_states(learning::make_macro_states(*layout)) {}
};

template <typename T>
py::array_t<T> array_of(const std::vector<T>& values, std::vector<py::ssize_t> shape) {
  py::array_t<T> out(shape);
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

// Integers as Gymnasium's vector infos hold them: int64.
py::array_t<std::int64_t> int64s_of(const std::vector<int>& values) {
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

template <typename T>
py::array_t<bool> bools_of(const std::vector<T>& values) {
  py::array_t<bool> out(static_cast<py::ssize_t>(values.size()));
  bool* data = out.mutable_data();
  for (std::size_t i = 0; i < values.size(); ++i) data[i] = values[i] != 0;
  return out;
}

// The per-cell layers a renderer or an analysis needs: wall (0 free, 1 wall, 2 cut off), goal, patch, macro.
py::dict cell_layers(const Space& space) {
  const discretisation::Lattice& lattice = space.layout->lattice();
  const int n = lattice.num_cells();
  std::vector<std::uint8_t> wall(n), goal(n);
  std::vector<int> patch(n), macro(n);
  std::vector<double> centre(2 * static_cast<std::size_t>(n));
  for (int c = 0; c < n; ++c) {
    wall[c] = space.layout->free_space().is_free(c) ? 0 : space.layout->is_cut_off(c) ? 2 : 1;
    goal[c] = space.layout->is_goal_cell(c) ? 1 : 0;
    patch[c] = space.layout->patch_of_cell(c);
    macro[c] = space.macro_states->of(c);
    const scenario::Vec2 p = lattice.centre(c);
    centre[2 * c] = p.x();
    centre[2 * c + 1] = p.y();
  }
  py::dict d;
  d["wall"] = array_of(wall, {n});
  d["goal"] = bools_of(goal);
  d["patch"] = array_of(patch, {n});
  d["macro_state"] = array_of(macro, {n});
  d["centre"] = array_of(centre, {n, 2});
  return d;
}

py::dict describe(const Space& space) {
  const scenario::Scenario& s = space.layout->scenario();
  const discretisation::Lattice& lattice = space.layout->lattice();
  py::dict d;
  d["name"] = s.name;
  d["variant"] = s.variant;
  d["backend"] = std::string(scenario::name_of(scenario::backend_names, s.physics.backend));
  d["lattice"] = std::string(scenario::name_of(scenario::lattice_names, s.discretisation.lattice));
  d["cols"] = lattice.cols();
  d["rows"] = lattice.rows();
  d["states"] = lattice.num_cells();
  d["actions"] = lattice.num_actions();
  d["macro_states"] = space.macro_states->count();
  d["bounds"] =
      py::make_tuple(s.world.bounds.xmin, s.world.bounds.ymin, s.world.bounds.xmax, s.world.bounds.ymax);
  d["robot_radius"] = s.robot.radius;
  d["speed"] = s.robot.speed;
  d["max_steps"] = s.experiment.max_steps;
  d["time_unit"] = space.layout->time_unit();
  std::vector<std::string> patches;
  for (const scenario::Patch& p : s.world.ground.patches) patches.push_back(p.name);
  d["patches"] = patches;
  return d;
}

// Calls from several Python threads into one world take turns: the mutex is taken with the GIL released, so
// a thread that waits for it never holds the GIL that the holder needs to finish (Box2D's allocator aborted
// under concurrent steps).
// Uncontended (the usual case), the turn is taken without giving up the GIL: a release and a reacquire
// cost about a microsecond per step.
std::unique_lock<std::mutex> take_turn(std::mutex& turn) {
  std::unique_lock<std::mutex> lock(turn, std::try_to_lock);
  if (lock.owns_lock()) return lock;
  py::gil_scoped_release release;
  lock.lock();
  return lock;
}

// One environment, stepped from Python one decision at a time.
class World {
 public:
  explicit World(const scenario::Scenario& s)
      : space_(s), environment_(world::make_environment(space_.layout)) {}

  py::tuple reset(std::optional<std::uint64_t> seed) {
    const auto turn = take_turn(turn_);
    return observation(environment_->reset(seed));
  }

  // (position, velocity, cell, patch, time, reward, discount, tau, terminated, truncated, collided, contacts,
  // restarted)
  py::tuple step(int action) {
    const auto turn = take_turn(turn_);
    world::StepResult r;
    {
      py::gil_scoped_release release;
      r = environment_->step(action);
    }
    const world::Observation& o = r.observation;
    return py::make_tuple(py::make_tuple(o.position.x(), o.position.y()),
                          py::make_tuple(o.velocity.x(), o.velocity.y()), o.cell, o.patch, o.time, r.reward,
                          r.discount, r.tau, r.terminated, r.truncated, r.collided, r.contacts, r.restarted);
  }

  int macro_state_of(int cell) const {
    if (cell < 0) return -1;
    if (cell >= space_.layout->lattice().num_cells()) {
      throw std::out_of_range("cell " + std::to_string(cell) + " is not a cell of the lattice, which has " +
                              std::to_string(space_.layout->lattice().num_cells()));
    }
    return space_.macro_states->of(cell);
  }
  [[nodiscard]] const Space& space() const { return space_; }

 private:
  static py::tuple observation(const world::Observation& o) {
    return py::make_tuple(py::make_tuple(o.position.x(), o.position.y()),
                          py::make_tuple(o.velocity.x(), o.velocity.y()), o.cell, o.patch, o.time);
  }

  Space space_;
  std::unique_ptr<world::Environment> environment_;
  std::mutex turn_;
};

// N environments stepped in C++ in one call; a step returns Gymnasium's tuple (observations, rewards,
// terminations, truncations, infos) built here, so that the Python side adds next to nothing per step.
class VectorWorld {
 public:
  enum class Kind { position, cell, macro };

  VectorWorld(const scenario::Scenario& s, int count, int threads, const std::string& observation, bool copy,
              const std::string& autoreset)
      : space_(s),
        environments_(space_.layout, count, threads, autoreset_of(autoreset)),
        kind_(kind_of(observation)),
        actions_(static_cast<std::size_t>(environments_.count())),
        copy_(copy),
        all_true_(read_only_trues(environments_.count())) {}

  py::tuple reset(std::optional<std::uint64_t> seed) {
    const auto turn = take_turn(turn_);
    {
      py::gil_scoped_release release;
      environments_.reset(seed, batch_);
    }
    return py::make_tuple(observations(), infos(false));
  }

  // A seed for each environment, None entries continuing their streams.
  py::tuple reset_each(const std::vector<std::optional<std::uint64_t>>& seeds) {
    const auto turn = take_turn(turn_);
    {
      py::gil_scoped_release release;
      environments_.reset(seeds, batch_);
    }
    return py::make_tuple(observations(), infos(false));
  }

  // int64, numpy's default integer, so that the usual actions array crosses without a converted copy.
  py::tuple step(const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& actions) {
    const auto turn = take_turn(turn_);
    if (actions.ndim() != 1 || actions.shape(0) != environments_.count()) {
      throw std::invalid_argument("actions must be a 1-D array of " + std::to_string(environments_.count()) +
                                  " integers, got shape " + shape_text(actions));
    }
    const std::int64_t* given = actions.data();
    const int a_count = space_.layout->lattice().num_actions();
    for (py::ssize_t i = 0; i < count(); ++i) {
      if (given[i] < 0 || given[i] >= a_count) {
        throw std::invalid_argument("actions must lie in [0, " + std::to_string(a_count) + "): environment " +
                                    std::to_string(i) + " got " + std::to_string(given[i]));
      }
      actions_[static_cast<std::size_t>(i)] = static_cast<int>(given[i]);
    }
    try {
      py::gil_scoped_release release;
      environments_.step(actions_.data(), batch_);
    } catch (const std::out_of_range& e) {
      throw std::invalid_argument(std::string("actions must lie in the action space: ") + e.what());
    }
    if (copy_ || kept_.empty()) {
      py::tuple fresh = py::make_tuple(observations(), array_of(batch_.reward, {count()}),
                                       bools_of(batch_.terminated), bools_of(batch_.truncated), infos(true));
      if (!copy_) kept_ = fresh;
      return fresh;
    }
    overwrite();
    return kept_;
  }

  [[nodiscard]] py::ssize_t count() const { return environments_.count(); }
  [[nodiscard]] const Space& space() const { return space_; }

 private:
  template <typename T, typename U>
  static void fill(py::handle array, const std::vector<U>& values) {
    auto a = py::reinterpret_borrow<py::array_t<T>>(array);
    T* data = a.mutable_data();
    for (std::size_t i = 0; i < values.size(); ++i) data[i] = static_cast<T>(values[i]);
  }

  // copy=False: the arrays of the first step's outcome, overwritten in place by every later step (Gymnasium's
  // vector environments offer the same with copy=False), so that a step creates no array.
  void overwrite() {
    const py::ssize_t n = count();
    write_observations(py::reinterpret_borrow<py::array>(kept_[0]), batch_.position, batch_.velocity,
                       batch_.cell);
    fill<double>(kept_[1], batch_.reward);
    fill<bool>(kept_[2], batch_.terminated);
    fill<bool>(kept_[3], batch_.truncated);
    const auto info = py::reinterpret_borrow<py::dict>(kept_[4]);
    std::vector<int> macro(static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < macro.size(); ++i) macro[i] = macro_of(batch_.cell[i]);
    fill<std::int64_t>(info["cell"], batch_.cell);
    fill<std::int64_t>(info["macro_state"], macro);
    fill<std::int64_t>(info["patch"], batch_.patch);
    fill<double>(info["tau"], batch_.tau);
    fill<double>(info["time"], batch_.time);
    fill<double>(info["discount"], batch_.discount);
    fill<bool>(info["collided"], batch_.collided);
    fill<std::int64_t>(info["contacts"], batch_.contacts);
    fill<bool>(info["restarted"], batch_.restarted);
    fill<bool>(info["reset"], batch_.reset);
    if (same_step()) {
      write_observations(py::reinterpret_borrow<py::array>(info["final_obs"]), batch_.final_position,
                         batch_.final_velocity, batch_.final_cell);
      fill<bool>(info["_final_obs"], batch_.reset);
    }
  }

  // After a step in SAME_STEP mode, "final_obs" holds the observation that ended each episode where
  // "_final_obs" (the entries whose observation is a new episode's first) is set.
  [[nodiscard]] py::dict infos(bool after_step) const {
    const py::ssize_t n = count();
    std::vector<int> macro(static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < macro.size(); ++i) macro[i] = macro_of(batch_.cell[i]);
    py::dict d;
    d["cell"] = int64s_of(batch_.cell);
    d["macro_state"] = int64s_of(macro);
    d["patch"] = int64s_of(batch_.patch);
    d["tau"] = array_of(batch_.tau, {n});
    d["time"] = array_of(batch_.time, {n});
    d["discount"] = array_of(batch_.discount, {n});
    d["collided"] = bools_of(batch_.collided);
    d["contacts"] = int64s_of(batch_.contacts);
    d["restarted"] = bools_of(batch_.restarted);
    d["reset"] = bools_of(batch_.reset);
    // Gymnasium's vector infos pair each key with "_key", which environments the entry holds: every one here,
    // so every key shares one read-only array of trues (ten fresh masks were a sixth of a grid step's cost).
    std::vector<std::string> keys;
    for (const auto& item : d) keys.push_back(py::str(item.first));
    for (const std::string& key : keys) d[py::str("_" + key)] = all_true_;
    if (same_step()) {
      d["final_obs"] = observations_of(batch_.final_position, batch_.final_velocity, batch_.final_cell);
      d["_final_obs"] = after_step ? bools_of(batch_.reset)
                                   : bools_of(std::vector<std::uint8_t>(static_cast<std::size_t>(n), 0));
    }
    return d;
  }

  static Kind kind_of(const std::string& observation) {
    if (observation == "position") return Kind::position;
    if (observation == "cell") return Kind::cell;
    if (observation == "macro") return Kind::macro;
    throw std::invalid_argument("observation must be one of position, cell, macro, got '" + observation +
                                "'");
  }

  static std::string shape_text(const py::array& a) {
    std::string text = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) text += (i ? ", " : "") + std::to_string(a.shape(i));
    return text + ")";
  }

  [[nodiscard]] bool same_step() const { return environments_.autoreset() == world::Autoreset::same_step; }

  static py::array_t<bool> read_only_trues(int n) {
    py::gil_scoped_acquire gil;  // built in the constructor, which runs with the GIL released
    py::array_t<bool> trues = bools_of(std::vector<std::uint8_t>(static_cast<std::size_t>(n), 1));
    trues.attr("setflags")(py::arg("write") = false);
    return trues;
  }

  [[nodiscard]] int macro_of(int cell) const { return cell < 0 ? -1 : space_.macro_states->of(cell); }

  static world::Autoreset autoreset_of(const std::string& mode) {
    if (mode == "next_step") return world::Autoreset::next_step;
    if (mode == "same_step") return world::Autoreset::same_step;
    throw std::invalid_argument("autoreset must be next_step or same_step, got '" + mode + "'");
  }

  [[nodiscard]] py::array observations() const {
    return observations_of(batch_.position, batch_.velocity, batch_.cell);
  }

  // The observations of every environment in the chosen kind, from positions, velocities and cells.
  [[nodiscard]] py::array observations_of(const std::vector<double>& position,
                                          const std::vector<double>& velocity,
                                          const std::vector<int>& cell) const {
    const py::ssize_t n = count();
    py::array out = kind_ == Kind::position ? py::array(py::array_t<float>({n, py::ssize_t{4}}))
                                            : py::array(py::array_t<std::int64_t>(n));
    write_observations(out, position, velocity, cell);
    return out;
  }

  void write_observations(py::array out, const std::vector<double>& position,
                          const std::vector<double>& velocity, const std::vector<int>& cell) const {
    const py::ssize_t n = count();
    if (kind_ == Kind::position) {
      float* data = static_cast<float*>(out.mutable_data());
      for (py::ssize_t i = 0; i < n; ++i) {
        data[4 * i] = static_cast<float>(position[2 * i]);
        data[4 * i + 1] = static_cast<float>(position[2 * i + 1]);
        data[4 * i + 2] = static_cast<float>(velocity[2 * i]);
        data[4 * i + 3] = static_cast<float>(velocity[2 * i + 1]);
      }
      return;
    }
    auto* data = static_cast<std::int64_t*>(out.mutable_data());
    for (py::ssize_t i = 0; i < n; ++i) data[i] = kind_ == Kind::cell ? cell[i] : macro_of(cell[i]);
  }

  Space space_;
  world::VectorEnvironment environments_;
  world::StepBatch batch_;
  Kind kind_;
  std::vector<int> actions_;
  bool copy_;
  py::tuple kept_;              // copy=False: the outcome handed out at every step
  py::array_t<bool> all_true_;  // every "_key" mask
  std::mutex turn_;
};

// A learner written in Python (docs/python.md: the cfq.Agent protocol), run by cfq's runner on cfq's worlds.
// Every call into Python holds the GIL, taken for a whole episode: runs in several threads take turns.
class PythonAgent final : public learning::Agent {
 public:
  PythonAgent(py::object instance, std::string observation,
              std::shared_ptr<const discretisation::MacroStates> macro, std::string label)
      : instance_(std::move(instance)),
        observation_(std::move(observation)),
        macro_states_(std::move(macro)),
        label_(std::move(label)) {}
  PythonAgent(const PythonAgent&) = delete;
  PythonAgent& operator=(const PythonAgent&) = delete;
  ~PythonAgent() override {
    py::gil_scoped_acquire gil;
    instance_ = py::object();
  }

  learning::EpisodeStats learn_episode(world::Environment& environment, core::Random& random,
                                       long long episode) override {
    return run(environment, random, episode, true);
  }
  learning::EpisodeStats greedy_episode(world::Environment& environment, core::Random& random) override {
    return run(environment, random, -1, false);
  }
  [[nodiscard]] std::string_view name() const override { return "python"; }
  void save_tables(const std::filesystem::path&) const override {}
  void load_tables(const std::filesystem::path&) override {
    throw std::invalid_argument("a Python agent's tables are its own: cfq cannot load them");
  }

 private:
  py::object observe(const world::Observation& o) const {
    if (observation_ == "cell") return py::int_(o.cell);
    if (observation_ == "macro") return py::int_(o.cell < 0 ? -1 : macro_states_->of(o.cell));
    py::array_t<float> a(4);
    float* d = a.mutable_data();
    d[0] = static_cast<float>(o.position.x());
    d[1] = static_cast<float>(o.position.y());
    d[2] = static_cast<float>(o.velocity.x());
    d[3] = static_cast<float>(o.velocity.y());
    return a;
  }

  py::dict info(const world::StepResult& r) const {
    py::dict d;
    d["cell"] = r.observation.cell;
    d["macro_state"] = r.observation.cell < 0 ? -1 : macro_states_->of(r.observation.cell);
    d["patch"] = r.observation.patch;
    d["tau"] = r.tau;
    d["discount"] = r.discount;
    d["collided"] = r.collided;
    d["contacts"] = r.contacts;
    d["restarted"] = r.restarted;
    d["time"] = r.observation.time;
    return d;
  }

  learning::EpisodeStats run(world::Environment& environment, core::Random& random, long long episode,
                             bool learn) {
    py::gil_scoped_acquire gil;
    try {
      learning::EpisodeStats stats;
      world::StepResult start;
      start.observation = environment.reset(random());
      start.discount = 1.0;
      py::object observation = observe(start.observation);
      py::dict details = info(start);
      instance_.attr("start_episode")(observation, details, learn, episode);
      const py::object act = instance_.attr("act");
      const py::object update = learn ? instance_.attr("learn") : py::object();
      const int a_count = environment.num_actions();
      while (true) {
        const py::object chosen = act(observation, details);
        const auto action = chosen.cast<long long>();
        if (action < 0 || action >= a_count) {
          throw std::invalid_argument(label_ + ".act returned " + std::to_string(action) + ", outside [0, " +
                                      std::to_string(a_count) + ")");
        }
        const world::StepResult step = environment.step(static_cast<int>(action));
        learning::record(stats, step);
        py::object next = observe(step.observation);
        py::dict next_details = info(step);
        if (learn)
          update(observation, action, step.reward, next, step.terminated, step.truncated, next_details);
        if (step.terminated || step.truncated) return stats;
        observation = std::move(next);
        details = std::move(next_details);
      }
    } catch (py::error_already_set& e) {
      // Python's error, as text, so that it crosses the runner's threads without Python state.
      throw std::runtime_error(label_ + ": " + e.what());
    } catch (const py::cast_error& e) {
      throw std::invalid_argument(label_ + ".act must return an integer action (" + e.what() + ")");
    }
  }

  py::object instance_;
  std::string observation_;
  std::shared_ptr<const discretisation::MacroStates> macro_states_;
  std::string label_;
};

// What a Python agent is told of its task when it is made (docs/python.md).
py::dict agent_spec(const learning::AgentContext& context, int run) {
  const world::Layout& layout = *context.layout;
  const scenario::Scenario& s = layout.scenario();
  py::dict spec;
  spec["variant"] = s.variant;
  spec["run"] = run;
  spec["backend"] = std::string(scenario::name_of(scenario::backend_names, s.physics.backend));
  spec["actions"] = layout.lattice().num_actions();
  spec["states"] = layout.lattice().num_cells();
  spec["macro_states"] = context.macro_states->count();
  spec["gamma"] = s.learning.gamma;
  spec["time_unit"] = layout.time_unit();
  spec["alpha"] = py::make_tuple(s.learning.alpha.initial, s.learning.alpha.decay);
  spec["epsilon"] = py::make_tuple(s.learning.epsilon.initial, s.learning.epsilon.decay);
  spec["episodes"] = s.experiment.episodes;
  spec["max_steps"] = s.experiment.max_steps;
  return spec;
}

// The agent class for a variant: `agents` is one class for every python variant, or a dict variant -> class.
py::object agent_class(const py::object& agents, const std::string& variant) {
  if (py::isinstance<py::dict>(agents)) {
    const py::dict table = agents.cast<py::dict>();
    if (!table.contains(variant)) {
      throw std::invalid_argument("variant " + variant +
                                  " has learning.algorithm python but agent= names no class for it");
    }
    return table[py::str(variant)];
  }
  return agents;
}

std::unique_ptr<learning::Agent> make_python_agent(const py::object& agents,
                                                   const learning::AgentContext& context, int run) {
  py::gil_scoped_acquire gil;
  const scenario::Scenario& s = context.layout->scenario();
  const py::object cls = agent_class(agents, s.variant);
  const std::string label = py::str(py::getattr(cls, "__name__", py::str("agent")));
  try {
    // The agent's own random numbers come from the run's seed, as every draw of a run does.
    const std::uint64_t seed = core::derive_seed(experiment::run_seed(s, run), "python-agent", 0);
    const py::object rng = py::module_::import("numpy").attr("random").attr("default_rng")(seed);
    py::object instance = cls(agent_spec(context, run), rng);
    std::string observation = py::str(py::getattr(instance, "observation", py::str("position")));
    if (observation != "position" && observation != "cell" && observation != "macro") {
      throw std::invalid_argument(label + ".observation must be position, cell or macro, got '" +
                                  observation + "'");
    }
    return std::make_unique<PythonAgent>(std::move(instance), std::move(observation), context.macro_states,
                                         label);
  } catch (py::error_already_set& e) {
    throw std::runtime_error(label + ": " + e.what());
  }
}

std::vector<scenario::Scenario> load(const std::string& path, const std::vector<std::string>& overrides) {
  return experiment::load_scenarios(path, overrides);
}

// The curves of a variant as arrays over blocks: the mean over runs, and each run's.
py::dict variant_curves(const experiment::VariantResult& v) {
  const std::size_t runs = v.runs.size();
  const std::size_t blocks = runs == 0 ? 0 : v.runs.front().blocks.size();
  std::vector<long long> end(blocks);
  std::vector<double> steps(runs * blocks), time(runs * blocks), reward(runs * blocks),
      collisions(runs * blocks), restarts(runs * blocks), reached(runs * blocks);
  for (std::size_t r = 0; r < runs; ++r) {
    for (std::size_t b = 0; b < blocks; ++b) {
      const experiment::BlockMeans& m = v.runs[r].blocks[b];
      end[b] = m.end_episode;
      steps[r * blocks + b] = m.means.steps;
      time[r * blocks + b] = m.means.time;
      reward[r * blocks + b] = m.means.reward;
      collisions[r * blocks + b] = m.means.collisions;
      restarts[r * blocks + b] = m.means.restarts;
      reached[r * blocks + b] = m.means.reached_goal;
    }
  }
  const auto shape =
      std::vector<py::ssize_t>{static_cast<py::ssize_t>(runs), static_cast<py::ssize_t>(blocks)};
  py::dict d;
  d["block_end_episode"] = array_of(end, {static_cast<py::ssize_t>(blocks)});
  d["steps"] = array_of(steps, shape);
  d["time_s"] = array_of(time, shape);
  d["return"] = array_of(reward, shape);
  d["collisions"] = array_of(collisions, shape);
  d["restarts"] = array_of(restarts, shape);
  d["reached_goal"] = array_of(reached, shape);
  return d;
}

py::dict final_stats(const experiment::VariantResult& v) {
  py::dict d;
  const auto put = [&](const char* key, double experiment::EpisodeMeans::*member) {
    const experiment::MeanError m = experiment::final_mean(v, member);
    d[key] = m.mean;
    d[(std::string(key) + "_stderr").c_str()] = m.error;
  };
  put("steps", &experiment::EpisodeMeans::steps);
  put("time_s", &experiment::EpisodeMeans::time);
  put("return", &experiment::EpisodeMeans::reward);
  put("collisions", &experiment::EpisodeMeans::collisions);
  put("restarts", &experiment::EpisodeMeans::restarts);
  put("reached_goal", &experiment::EpisodeMeans::reached_goal);
  if (v.optimal_mean_steps) d["optimal_steps"] = *v.optimal_mean_steps;
  if (!v.best_q_runs.empty()) d["best_q_steps"] = experiment::mean_and_error(v.best_q_runs).mean;
  d["states"] = v.states;
  d["macro_states"] = v.macro_states;
  d["actions"] = v.actions;
  d["runs"] = v.runs.size();
  d["decisions"] = v.decisions;  // in this call's runs (resumed ones excluded)
  d["thread_seconds"] = v.seconds;
  return d;
}

py::dict run(const std::string& path, std::optional<int> runs, std::optional<long long> episodes,
             std::optional<int> threads, const std::vector<std::string>& overrides,
             std::optional<std::filesystem::path> out, bool resume, bool force, const py::object& agents) {
  std::vector<std::string> all = overrides;
  if (runs) all.push_back("experiment.runs=" + std::to_string(*runs));
  if (episodes) all.push_back("experiment.episodes=" + std::to_string(*episodes));
  const std::vector<scenario::Scenario> variants = experiment::load_scenarios(path, all);
  experiment::RunnerOptions options;
  // Without an output directory the runs still need a place for their records: a fresh temporary folder,
  // removed afterwards, so that nothing of an earlier call is resumed.
  const bool temporary = !out;
  options.out = out ? *out
                    : std::filesystem::temp_directory_path() /
                          ("cfq-python-" + std::to_string(reinterpret_cast<std::uintptr_t>(&options)) + "-" +
                           std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  options.threads = threads.value_or(0);
  options.resume = resume;
  options.force = force;
  std::vector<std::string> warnings;
  options.on_warning = [&](const std::string& w) { warnings.push_back(w); };
  if (!agents.is_none()) {
    options.external_agent = [&agents](const learning::AgentContext& context, int run) {
      return make_python_agent(agents, context, run);
    };
  }
  experiment::ExperimentResult result;
  {
    py::gil_scoped_release release;
    try {
      result = experiment::run_experiment(variants, options);
      if (!temporary) experiment::write_outputs(result, options.out);
    } catch (...) {
      if (temporary) std::filesystem::remove_all(options.out);
      throw;
    }
    if (temporary) std::filesystem::remove_all(options.out);
  }
  py::dict curves, summary;
  for (const experiment::VariantResult& v : result.variants) {
    curves[py::str(v.scenario.variant)] = variant_curves(v);
    summary[py::str(v.scenario.variant)] = final_stats(v);
  }
  py::dict d;
  d["curves"] = curves;
  d["summary"] = summary;
  d["warnings"] = warnings;
  d["threads"] = result.threads;
  d["wall_seconds"] = result.wall_seconds;
  d["out"] = out ? py::cast(out->string()) : py::none();
  return d;
}

// A row-major table as a numpy array over its own memory, without a copy: the array owns the table.
py::array_t<double> table_array(learning::QTable table) {
  auto owned = std::make_unique<learning::QTable>(std::move(table));
  const auto rows = static_cast<py::ssize_t>(owned->rows());
  const auto cols = static_cast<py::ssize_t>(owned->cols());
  double* data = owned->data();
  const py::capsule free_table(owned.release(), [](void* p) { delete static_cast<learning::QTable*>(p); });
  return py::array_t<double>(
      {rows, cols},
      {cols * static_cast<py::ssize_t>(sizeof(double)), static_cast<py::ssize_t>(sizeof(double))}, data,
      free_table);
}

py::tuple exact_flow(const scenario::Scenario& s) {
  learning::CompulsoryFlow flow = [&] {
    py::gil_scoped_release release;
    const world::Layout layout(s);
    return learning::exact_flow(layout, s.learning.flow, s.learning.cfq.pi_tf);
  }();
  py::array_t<bool> rtf(flow.num_states());
  for (int c = 0; c < flow.num_states(); ++c) rtf.mutable_at(c) = flow.in_rtf(c);
  return py::make_tuple(table_array(flow.table()), rtf);
}

// The tables a run wrote of a variant's first run (OUT/tables/VARIANT): Q over S or M, and N_TF for CFQ.
py::dict tables(const std::filesystem::path& out, const std::string& variant) {
  const std::filesystem::path dir = out / "tables" / experiment::file_name(variant);
  const std::vector<scenario::Scenario> loaded = experiment::load_scenarios(dir / "scenario.yaml");
  const scenario::Scenario& s = loaded.front();
  const learning::Learner& learner = learning::learner(s.learning.algorithm);
  const Space space(s);
  const auto& lattice = space.layout->lattice();
  const bool on_macro = learner.traits.tables_on_macro_states;
  py::dict d;
  d["on"] = on_macro ? "M" : "S";
  d["q"] = table_array(
      learning::load_table("q", on_macro ? space.macro_states->count() : space.layout->num_states(),
                           lattice.num_actions(), dir / "q.txt"));
  if (std::filesystem::exists(dir / "flow.txt")) {
    learning::CompulsoryFlow flow(lattice, s.learning.flow.n_min, s.learning.cfq.pi_tf);
    flow.load_values(dir / "flow.txt");
    d["n_tf"] = table_array(flow.table());
  }
  return d;
}

py::dict optimum(const scenario::Scenario& s) {
  learning::OptimalSteps optimal = [&] {
    py::gil_scoped_release release;
    const world::Layout layout(s);
    return learning::optimal_steps(layout);
  }();
  py::dict d;
  const auto n = static_cast<py::ssize_t>(optimal.steps.size());
  d["steps"] = array_of(optimal.steps, {n});
  d["policy"] = array_of(optimal.policy, {n});
  d["mean_from_starts"] = optimal.mean_from_starts;
  d["sweeps"] = optimal.sweeps;
  return d;
}

}  // namespace

PYBIND11_MODULE(_cfq, m) {
  m.doc() = "cfq's C++ core; use the cfq package (make_env, make_vec_env, run)";
  // Bad input is a ValueError with the located one-line message the CLI prints; an I/O failure an OSError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const scenario::ScenarioError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const core::IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });

  py::class_<scenario::Scenario>(m, "Scenario")
      .def_readonly("name", &scenario::Scenario::name)
      .def_readonly("variant", &scenario::Scenario::variant)
      .def_readonly("source_file", &scenario::Scenario::source_file)
      .def_readonly("seed", &scenario::Scenario::seed)
      .def_property_readonly("max_steps", [](const scenario::Scenario& s) { return s.experiment.max_steps; })
      // The effective scenario, every default filled and every file path absolute: what a pickled
      // environment keeps of its scenario (load_scenarios reads it back as the same scenario).
      .def("to_yaml", [](const scenario::Scenario& s) { return scenario::to_yaml(s); })
      .def("to_yaml", [](const scenario::Scenario& s) { return scenario::to_yaml(s); })
      .def("__repr__",
           [](const scenario::Scenario& s) { return "<cfq.Scenario " + s.name + "/" + s.variant + ">"; });
  m.def("load_scenarios", &load, py::arg("path"), py::arg("overrides") = std::vector<std::string>{},
        py::call_guard<py::gil_scoped_release>());
  m.def("select_variants", &scenario::select_variants, py::arg("variants"), py::arg("names"),
        py::arg("path"));

  py::class_<World>(m, "World")
      .def(py::init<const scenario::Scenario&>(), py::call_guard<py::gil_scoped_release>())
      .def("reset", &World::reset, py::arg("seed") = py::none())
      .def("step", &World::step)
      .def("macro_state_of", &World::macro_state_of)
      .def("describe", [](const World& w) { return describe(w.space()); })
      .def("cells", [](const World& w) { return cell_layers(w.space()); });

  py::class_<VectorWorld>(m, "VectorWorld")
      .def(py::init<const scenario::Scenario&, int, int, const std::string&, bool, const std::string&>(),
           py::arg("scenario"), py::arg("num_envs"), py::arg("threads") = world::default_vector_threads,
           py::arg("observation") = "position", py::arg("copy") = true, py::arg("autoreset") = "next_step",
           py::call_guard<py::gil_scoped_release>())
      .def("reset", &VectorWorld::reset, py::arg("seed") = py::none())
      .def("reset_each", &VectorWorld::reset_each, py::arg("seeds"))
      .def("step", &VectorWorld::step)
      .def_property_readonly("num_envs", &VectorWorld::count)
      .def("describe", [](const VectorWorld& w) { return describe(w.space()); })
      .def("cells", [](const VectorWorld& w) { return cell_layers(w.space()); });

  m.attr("max_vector_environments") = world::max_vector_environments;
  m.attr("default_vector_threads") = world::default_vector_threads;
  m.def("run", &run, py::arg("path"), py::arg("runs") = py::none(), py::arg("episodes") = py::none(),
        py::arg("threads") = py::none(), py::arg("overrides") = std::vector<std::string>{},
        py::arg("out") = py::none(), py::arg("resume") = false, py::arg("force") = false,
        py::arg("agent") = py::none());
  m.def("exact_flow", &exact_flow, py::arg("scenario"));
  m.def("optimum", &optimum, py::arg("scenario"));
  m.def("tables", &tables, py::arg("out"), py::arg("variant"));
}
