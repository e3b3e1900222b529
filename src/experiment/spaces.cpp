#include "cfq/experiment/spaces.hpp"

#include <unordered_set>

#include "cfq/core/random.hpp"
#include "cfq/learning/cfq_settings.hpp"
#include "cfq/scenario/emit.hpp"

namespace cfq::experiment {

namespace {

// The whole scenario as written: its name, variant and every key (a map file it names is not read again:
// the spaces live in one process, between the front door and the runner).
std::uint64_t key_of(const scenario::Scenario& scenario) {
  return core::derive_seed(0, scenario::to_yaml(scenario) + "\nvariant: " + scenario.variant, 2);
}

}  // namespace

std::shared_ptr<const discretisation::MacroStates> build_macro_states(const world::Layout& layout) {
  return std::make_shared<const discretisation::MacroStates>(discretisation::MacroStates::build(
      layout.lattice(), layout.free_space(), learning::macro_states_config(layout), layout.goal_cells()));
}

Space build_space(const scenario::Scenario& scenario, const world::BackendRegistry& backends) {
  Space space;
  space.layout = std::make_shared<const world::Layout>(scenario, backends);
  space.macro_states = build_macro_states(*space.layout);
  return space;
}

void Spaces::keep(const scenario::Scenario& scenario, Space space) {
  spaces_.insert_or_assign(key_of(scenario), std::move(space));
}

const Space* Spaces::find(const scenario::Scenario& scenario) const {
  const auto found = spaces_.find(key_of(scenario));
  return found == spaces_.end() ? nullptr : &found->second;
}

void Spaces::keep_only(const std::vector<scenario::Scenario>& scenarios) {
  std::unordered_set<std::uint64_t> wanted;
  for (const scenario::Scenario& s : scenarios) wanted.insert(key_of(s));
  std::erase_if(spaces_, [&](const auto& entry) { return !wanted.contains(entry.first); });
}

}  // namespace cfq::experiment
