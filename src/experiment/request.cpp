#include "cfq/experiment/request.hpp"

#include <algorithm>

#include "cfq/experiment/load.hpp"
#include "cfq/scenario/variant_selection.hpp"

namespace cfq::experiment {

LoadedRequest load_request(const Request& request, const world::BackendRegistry& backends) {
  std::vector<std::string> overrides = request.overrides;
  if (request.runs) overrides.push_back("experiment.runs=" + std::to_string(*request.runs));
  if (request.episodes) overrides.push_back("experiment.episodes=" + std::to_string(*request.episodes));
  auto spaces = std::make_shared<Spaces>();
  LoadedRequest loaded;
  std::vector<scenario::Scenario> all = load_scenarios(request.file, overrides, backends, spaces.get());
  loaded.variants = scenario::select_variants(all, request.variants, request.file);
  for (scenario::Scenario& s : all) {
    loaded.order.push_back(s.variant);
    const bool chosen = std::any_of(loaded.variants.begin(), loaded.variants.end(),
                                    [&](const scenario::Scenario& c) { return c.variant == s.variant; });
    if (!chosen) loaded.others.push_back(std::move(s));
  }
  // The others' spaces are not kept: their runs are only read, after the chosen ones ran.
  spaces->keep_only(loaded.variants);
  loaded.spaces = std::move(spaces);
  return loaded;
}

std::filesystem::path default_output(const std::vector<scenario::Scenario>& variants) {
  return variants.front().output.dir;
}

}  // namespace cfq::experiment
