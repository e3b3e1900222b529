#include "cfq/scenario/variant_selection.hpp"

#include <algorithm>
#include <stdexcept>

namespace cfq::scenario {

namespace {

// A variant is chosen by its name; the points of a sweep of it ("NAME,key=value") by its name too.
bool is_named(const Scenario& v, const std::string& name) {
  if (v.variant == name) return true;
  return !v.sweep.empty() && v.variant.size() > name.size() && v.variant.compare(0, name.size(), name) == 0 &&
         v.variant[name.size()] == ',';
}

bool has_variant(const std::vector<Scenario>& variants, const std::string& name) {
  return std::any_of(variants.begin(), variants.end(), [&](const Scenario& v) { return is_named(v, name); });
}

std::string known_names(const std::vector<Scenario>& variants) {
  std::string names;
  for (const Scenario& v : variants) names += (names.empty() ? "" : ", ") + v.variant;
  return names;
}

}  // namespace

std::vector<Scenario> select_variants(std::vector<Scenario> variants, const std::vector<std::string>& names,
                                      const std::filesystem::path& file) {
  if (names.empty()) return variants;
  for (const std::string& name : names) {
    if (!has_variant(variants, name)) {
      throw std::invalid_argument(file.string() + ": no variant '" + name +
                                  "' (there are: " + known_names(variants) + ")");
    }
  }
  std::erase_if(variants, [&](const Scenario& v) {
    return std::none_of(names.begin(), names.end(),
                        [&](const std::string& name) { return is_named(v, name); });
  });
  return variants;
}

}  // namespace cfq::scenario
