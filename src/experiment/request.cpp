#include "cfq/experiment/request.hpp"

#include "cfq/experiment/load.hpp"
#include "cfq/scenario/variant_selection.hpp"

namespace cfq::experiment {

LoadedRequest load_request(const Request& request, const world::BackendRegistry& backends) {
  std::vector<std::string> overrides = request.overrides;
  if (request.runs) overrides.push_back("experiment.runs=" + std::to_string(*request.runs));
  if (request.episodes) overrides.push_back("experiment.episodes=" + std::to_string(*request.episodes));
  auto spaces = std::make_shared<Spaces>();
  LoadedRequest loaded;
  loaded.variants = scenario::select_variants(load_scenarios(request.file, overrides, backends, spaces.get()),
                                              request.variants, request.file);
  spaces->keep_only(loaded.variants);
  loaded.spaces = std::move(spaces);
  return loaded;
}

std::filesystem::path default_output(const std::vector<scenario::Scenario>& variants) {
  return variants.front().output.dir;
}

}  // namespace cfq::experiment
