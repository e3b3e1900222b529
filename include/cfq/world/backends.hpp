// The registry of world backends: one line per backend in src/world/backends.cpp, each backend's entry in its
// own file. A registry is a value: a test (or a program of one's own) extends the built-in one with a backend
// of its own and builds its Layouts with it, without touching the library.
#pragma once

#include <string_view>
#include <vector>

#include "cfq/world/backend.hpp"

namespace cfq::world {

class BackendRegistry {
 public:
  explicit BackendRegistry(std::vector<const Backend*> backends);

  // Throws std::invalid_argument naming the known backends when `name` is none of them.
  [[nodiscard]] const Backend& find(std::string_view name) const;
  [[nodiscard]] std::vector<std::string_view> names() const;
  // This registry and `extra` (a name already here is refused: std::invalid_argument). The registry holds
  // `extra` by address, and so does every Layout built with it: it must outlive them (a static or a global
  // constant, as the built-in entries are).
  [[nodiscard]] BackendRegistry with(const Backend& extra) const;

 private:
  std::vector<const Backend*> backends_;
};

// box2d and grid.
[[nodiscard]] const BackendRegistry& builtin_backends();

}  // namespace cfq::world
