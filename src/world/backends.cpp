#include "cfq/world/backends.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "cfq/world/box2d_world.hpp"
#include "cfq/world/grid_world.hpp"

namespace cfq::world {

BackendRegistry::BackendRegistry(std::vector<const Backend*> backends) : backends_(std::move(backends)) {}

const Backend& BackendRegistry::find(std::string_view name) const {
  const auto it =
      std::find_if(backends_.begin(), backends_.end(), [&](const Backend* b) { return b->name == name; });
  if (it != backends_.end()) return **it;
  std::string known;
  for (const std::string_view n : names()) known += (known.empty() ? "" : " | ") + std::string(n);
  throw std::invalid_argument("physics.backend: unknown backend '" + std::string(name) + "' (one of " +
                              known + ")");
}

std::vector<std::string_view> BackendRegistry::names() const {
  std::vector<std::string_view> names;
  for (const Backend* b : backends_) names.push_back(b->name);
  return names;
}

BackendRegistry BackendRegistry::with(const Backend& extra) const {
  const auto known = names();
  if (std::find(known.begin(), known.end(), extra.name) != known.end())
    throw std::invalid_argument("a backend named '" + std::string(extra.name) + "' is registered already");
  std::vector<const Backend*> backends = backends_;
  backends.push_back(&extra);
  return BackendRegistry(std::move(backends));
}

const BackendRegistry& builtin_backends() {
  // Constant data, built once: the registration of every backend.
  static const BackendRegistry registered({&box2d_backend(), &grid_backend()});
  return registered;
}

}  // namespace cfq::world
