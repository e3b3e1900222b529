#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "cfq/world/environment.hpp"
#include "cfq/world/vector_environment.hpp"
#include "shared.hpp"

namespace cfq::python {

namespace {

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
  d["backend"] = s.physics.backend;
  d["lattice"] = std::string(scenario::name_of(scenario::lattice_names, s.discretisation.lattice));
  d["cols"] = lattice.cols();
  d["rows"] = lattice.rows();
  d["states"] = lattice.num_cells();
  d["actions"] = space.layout->num_actions();
  d["drive"] = std::string(space.layout->actions().differential() ? "differential" : "holonomic");
  d["headings"] = space.layout->headings().sectors();
  if (space.layout->actions().differential()) {
    py::list commands;
    for (int a = 0; a < space.layout->num_actions(); ++a)
      commands.append(py::make_tuple(space.layout->actions().speed(a), space.layout->actions().turn_rate(a)));
    d["commands"] = commands;
  }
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
      : space_(space_of(s)), environment_(world::make_environment(space_.layout)) {}

  py::tuple reset(std::optional<std::uint64_t> seed) {
    const auto turn = take_turn(turn_);
    return observation(environment_->reset(seed));
  }

  // (position, velocity, cell, patch, time, reward, discount, tau, terminated, truncated, collided, contacts,
  // restarted, heading)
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
                          r.discount, r.tau, r.terminated, r.truncated, r.collided, r.contacts, r.restarted,
                          o.heading);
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
  // (position, velocity, cell, patch, time, heading)
  static py::tuple observation(const world::Observation& o) {
    return py::make_tuple(py::make_tuple(o.position.x(), o.position.y()),
                          py::make_tuple(o.velocity.x(), o.velocity.y()), o.cell, o.patch, o.time, o.heading);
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
      : space_(space_of(s)),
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
    const int a_count = space_.layout->num_actions();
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

  // Where every robot is after the last reset or step, whatever the observation: (positions n x 2, headings),
  // what render() draws.
  [[nodiscard]] py::tuple poses() {
    const auto turn = take_turn(turn_);
    return py::make_tuple(array_of(batch_.position, {count(), py::ssize_t{2}}),
                          array_of(batch_.heading, {count()}));
  }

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
    write_observations(py::reinterpret_borrow<py::array>(kept_[0]), batch_.position, batch_.velocity,
                       batch_.heading, batch_.cell);
    fill<double>(kept_[1], batch_.reward);
    fill<bool>(kept_[2], batch_.terminated);
    fill<bool>(kept_[3], batch_.truncated);
    const auto info = py::reinterpret_borrow<py::dict>(kept_[4]);
    fill_info(info, step_columns());
    fill<bool>(info["reset"], batch_.reset);
    if (same_step()) {
      write_observations(py::reinterpret_borrow<py::array>(info["final_obs"]), batch_.final_position,
                         batch_.final_velocity, batch_.final_heading, batch_.final_cell);
      fill<bool>(info["_final_obs"], batch_.reset);
      fill_info(py::reinterpret_borrow<py::dict>(info["final_info"]), final_columns());
      fill<bool>(info["_final_info"], batch_.reset);
    }
  }

  // The columns of cfq's info keys: those of each environment's step, or (SAME_STEP) of the step that ended
  // its episode. One layout serves infos, final_info and their in-place refills.
  struct InfoColumns {
    const std::vector<int>& cell;
    const std::vector<int>& patch;
    const std::vector<double>& tau;
    const std::vector<double>& time;
    const std::vector<double>& discount;
    const std::vector<std::uint8_t>& collided;
    const std::vector<int>& contacts;
    const std::vector<std::uint8_t>& restarted;
  };
  [[nodiscard]] InfoColumns step_columns() const {
    return {batch_.cell,     batch_.patch,    batch_.tau,      batch_.time,
            batch_.discount, batch_.collided, batch_.contacts, batch_.restarted};
  }
  [[nodiscard]] InfoColumns final_columns() const {
    return {batch_.final_cell,     batch_.final_patch,    batch_.final_tau,      batch_.final_time,
            batch_.final_discount, batch_.final_collided, batch_.final_contacts, batch_.final_restarted};
  }

  [[nodiscard]] std::vector<int> macro_states_of(const std::vector<int>& cells) const {
    std::vector<int> macro(cells.size());
    for (std::size_t i = 0; i < macro.size(); ++i) macro[i] = macro_of(cells[i]);
    return macro;
  }

  // cfq's info keys as fresh arrays (and "reset" where given), each with its "_key" mask `mask`, one shared
  // array for all of them.
  [[nodiscard]] py::dict info_dict(const InfoColumns& c, const py::array_t<bool>& mask,
                                   const std::vector<std::uint8_t>* reset = nullptr) const {
    const py::ssize_t n = count();
    py::dict d;
    d["cell"] = int64s_of(c.cell);
    d["macro_state"] = int64s_of(macro_states_of(c.cell));
    d["patch"] = int64s_of(c.patch);
    d["tau"] = array_of(c.tau, {n});
    d["time"] = array_of(c.time, {n});
    d["discount"] = array_of(c.discount, {n});
    d["collided"] = bools_of(c.collided);
    d["contacts"] = int64s_of(c.contacts);
    d["restarted"] = bools_of(c.restarted);
    if (reset != nullptr) d["reset"] = bools_of(*reset);
    std::vector<std::string> keys;
    for (const auto& item : d) keys.push_back(py::str(item.first));
    for (const std::string& key : keys) d[py::str("_" + key)] = mask;
    return d;
  }

  // copy=False: info_dict's arrays overwritten in place.
  void fill_info(const py::dict& d, const InfoColumns& c) const {
    fill<std::int64_t>(d["cell"], c.cell);
    fill<std::int64_t>(d["macro_state"], macro_states_of(c.cell));
    fill<std::int64_t>(d["patch"], c.patch);
    fill<double>(d["tau"], c.tau);
    fill<double>(d["time"], c.time);
    fill<double>(d["discount"], c.discount);
    fill<bool>(d["collided"], c.collided);
    fill<std::int64_t>(d["contacts"], c.contacts);
    fill<bool>(d["restarted"], c.restarted);
  }

  // After a step in SAME_STEP mode, "final_obs" holds the observation that ended each episode where
  // "_final_obs" (the entries whose observation is a new episode's first) is set.
  [[nodiscard]] py::dict infos(bool after_step) const {
    // Gymnasium's vector infos pair each key with "_key", which environments the entry holds: every one here,
    // so every key shares one read-only array of trues (ten fresh masks were a sixth of a grid step's cost).
    py::dict d = info_dict(step_columns(), all_true_, &batch_.reset);
    if (same_step()) {
      // After a step, the entries whose observation is a new episode's first; after a reset, none.
      const auto ended = [&] {
        return after_step ? bools_of(batch_.reset)
                          : bools_of(std::vector<std::uint8_t>(static_cast<std::size_t>(count()), 0));
      };
      d["final_obs"] = observations_of(batch_.final_position, batch_.final_velocity, batch_.final_heading,
                                       batch_.final_cell);
      d["_final_obs"] = ended();
      // Gymnasium's "final_info": a dict of arrays whose "_key" masks are the one array "_final_info" is.
      const py::array_t<bool> final_mask = ended();
      d["final_info"] = info_dict(final_columns(), final_mask);
      d["_final_info"] = final_mask;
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
    return observations_of(batch_.position, batch_.velocity, batch_.heading, batch_.cell);
  }

  // A position observation's width: x, y, vx, vy, and a differential drive's theta.
  [[nodiscard]] py::ssize_t width() const { return space_.layout->actions().differential() ? 5 : 4; }

  // The observations of every environment in the chosen kind, from positions, velocities, headings and cells.
  [[nodiscard]] py::array observations_of(const std::vector<double>& position,
                                          const std::vector<double>& velocity,
                                          const std::vector<double>& heading,
                                          const std::vector<int>& cell) const {
    const py::ssize_t n = count();
    py::array out = kind_ == Kind::position ? py::array(py::array_t<float>({n, width()}))
                                            : py::array(py::array_t<std::int64_t>(n));
    write_observations(out, position, velocity, heading, cell);
    return out;
  }

  void write_observations(py::array out, const std::vector<double>& position,
                          const std::vector<double>& velocity, const std::vector<double>& heading,
                          const std::vector<int>& cell) const {
    const py::ssize_t n = count();
    if (kind_ == Kind::position) {
      float* data = static_cast<float*>(out.mutable_data());
      const py::ssize_t w = width();
      for (py::ssize_t i = 0; i < n; ++i) {
        data[w * i] = static_cast<float>(position[2 * i]);
        data[w * i + 1] = static_cast<float>(position[2 * i + 1]);
        data[w * i + 2] = static_cast<float>(velocity[2 * i]);
        data[w * i + 3] = static_cast<float>(velocity[2 * i + 1]);
        if (w == 5) data[w * i + 4] = static_cast<float>(heading[i]);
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

}  // namespace

void bind_worlds(py::module_& m) {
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
      .def("poses", &VectorWorld::poses)
      .def_property_readonly("num_envs", &VectorWorld::count)
      .def("describe", [](const VectorWorld& w) { return describe(w.space()); })
      .def("cells", [](const VectorWorld& w) { return cell_layers(w.space()); });

  m.attr("max_vector_environments") = world::max_vector_environments;
  m.attr("default_vector_threads") = world::default_vector_threads;
}

}  // namespace cfq::python
