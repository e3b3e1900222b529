// The front door: a scenario file to validated variants. Parsing and range checks are scenario/'s
// (scenario::variant_documents, scenario::parse_scenario); every check that needs the lattice, the free
// space, reachability, the macro-states or the learner registry is made here, a layer above both, each
// refused at its place in the file (FILE:LINE:COLUMN: KEY: what is wrong).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cfq/experiment/spaces.hpp"
#include "cfq/scenario/config.hpp"
#include "cfq/scenario/document.hpp"
#include "cfq/world/backends.hpp"

namespace cfq::experiment {

// One validated Scenario per variant (or the scenario itself when it has none), sweep points expanded;
// physics.backend must name one of `backends`. Throws scenario::ScenarioError on any problem. The checks
// build each variant's layout and macro-states; given `spaces`, they are kept there for the runner
// (RunnerOptions::spaces), which then does not build them again.
[[nodiscard]] std::vector<scenario::Scenario> load_scenarios(
    const std::filesystem::path& file, const std::vector<std::string>& overrides = {},
    const world::BackendRegistry& backends = world::builtin_backends(), Spaces* spaces = nullptr);

// Each variant's space as the checks built it, in the variants' order (its layout holds the variant's
// scenario): for the commands that look at spaces rather than run them (cfq check, map, flow, simulate).
[[nodiscard]] std::vector<Space> load_spaces(
    const std::filesystem::path& file, const std::vector<std::string>& overrides = {},
    const world::BackendRegistry& backends = world::builtin_backends());
// Those of the variants named (`cfq check --variant`, `cfq map --variant`; all when `variants` is empty), in
// the file's order; an unknown name throws std::invalid_argument listing the known ones
// (scenario::select_variants).
[[nodiscard]] std::vector<Space> load_spaces(const std::filesystem::path& file,
                                             const std::vector<std::string>& overrides,
                                             const std::vector<std::string>& variants);

// One merged document (scenario::variant_documents) parsed and checked as load_scenarios does.
[[nodiscard]] scenario::Scenario load_scenario(
    const scenario::Node& document, const world::BackendRegistry& backends = world::builtin_backends(),
    Spaces* spaces = nullptr);

}  // namespace cfq::experiment
