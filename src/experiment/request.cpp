#include "cfq/experiment/request.hpp"

#include "cfq/experiment/load.hpp"
#include "cfq/scenario/variant_selection.hpp"

namespace cfq::experiment {

std::vector<scenario::Scenario> load_request(const Request& request) {
  std::vector<std::string> overrides = request.overrides;
  if (request.runs) overrides.push_back("experiment.runs=" + std::to_string(*request.runs));
  if (request.episodes) overrides.push_back("experiment.episodes=" + std::to_string(*request.episodes));
  return scenario::select_variants(load_scenarios(request.file, overrides), request.variants, request.file);
}

std::filesystem::path default_output(const std::vector<scenario::Scenario>& variants) {
  return variants.front().output.dir;
}

}  // namespace cfq::experiment
