// What `cfq run`, `cfq compare` and `cfq.run` share: a scenario file and what the caller asks of it, loaded
// into the variants to run. A front end then runs them (run_experiment, or the MPI runner) and writes the
// outputs of a complete result (write_outputs): three steps, three functions.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cfq/experiment/spaces.hpp"
#include "cfq/scenario/config.hpp"
#include "cfq/world/backends.hpp"

namespace cfq::experiment {

struct Request {
  std::filesystem::path file;
  std::vector<std::string> overrides;  // KEY.PATH=VALUE, in order
  std::vector<std::string> variants;   // only the variants of these names (all when empty)
  std::optional<int> runs;             // experiment.runs, after the overrides
  std::optional<long long> episodes;   // experiment.episodes, after the overrides
};

// The variants to run and the spaces the front door built for them, to hand on in RunnerOptions::spaces.
struct LoadedRequest {
  std::vector<scenario::Scenario> variants;
  std::shared_ptr<const Spaces> spaces;
  // The file's variants not chosen (a request naming some): their runs already on disk stay in the outputs
  // (kept_variants), and the names of all, in the file's order, to write them in.
  std::vector<scenario::Scenario> others;
  std::vector<std::string> order;
};

// The request's variants: the file through the front door (experiment::load_scenarios) with the overrides,
// then runs and episodes, then chosen by name (scenario::select_variants), with the spaces of those chosen.
// Throws ScenarioError or std::invalid_argument with the located message.
[[nodiscard]] LoadedRequest load_request(const Request& request,
                                         const world::BackendRegistry& backends = world::builtin_backends());

// Where a run's outputs go unless a folder is given: the first variant's output.dir.
[[nodiscard]] std::filesystem::path default_output(const std::vector<scenario::Scenario>& variants);

}  // namespace cfq::experiment
