// The spaces of a validated scenario, built once: the front door (experiment/load.hpp) builds them for its
// checks and keeps them here; the runner (experiment/plan.hpp) takes them instead of building them again.
#pragma once

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "cfq/discretisation/macro_states.hpp"
#include "cfq/scenario/config.hpp"
#include "cfq/world/backends.hpp"
#include "cfq/world/layout.hpp"

namespace cfq::experiment {

// What every run of a scenario shares and a check reads: the lattice, free space, goal, starts and
// reachability (world::Layout) and the macro-states.
struct Space {
  std::shared_ptr<const world::Layout> layout;
  std::shared_ptr<const discretisation::MacroStates> macro_states;
};

// The macro-states of a layout's scenario, as its learner resolves their configuration
// (learning::macro_states_config: an automatic target follows the run's length and the planning).
[[nodiscard]] std::shared_ptr<const discretisation::MacroStates> build_macro_states(
    const world::Layout& layout);

// The space of a scenario built as it is, without the front door's located checks: for a scenario the runner
// was given without one, or a scenario object from Python.
[[nodiscard]] Space build_space(const scenario::Scenario& scenario,
                                const world::BackendRegistry& backends = world::builtin_backends());

// Spaces by scenario: a space is found only for a scenario equal in every key to the one it was built for
// (runs and output included), so that a scenario changed after loading gets a space of its own.
class Spaces {
 public:
  void keep(const scenario::Scenario& scenario, Space space);
  [[nodiscard]] const Space* find(const scenario::Scenario& scenario) const;
  // Only the spaces of these scenarios stay (after a choice of variants).
  void keep_only(const std::vector<scenario::Scenario>& scenarios);
  [[nodiscard]] std::size_t size() const { return spaces_.size(); }

 private:
  std::unordered_map<std::uint64_t, Space> spaces_;
};

}  // namespace cfq::experiment
