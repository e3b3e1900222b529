// Calls `body` with the environment as its concrete backend type, so that episode loops written as templates
// (the learners') call the built-in backends' final step() directly (inlined, devirtualised) in the hot loop;
// any other backend (a registry's extension) through the virtual interface. The one place above a backend's
// own files that names the built-in backends' classes.
#pragma once

#include "cfq/world/box2d_world.hpp"
#include "cfq/world/grid_world.hpp"

namespace cfq::world {

template <class Body>
decltype(auto) dispatch(Environment& environment, Body&& body) {
  if (auto* grid = dynamic_cast<GridWorld*>(&environment)) return body(*grid);
  if (auto* box2d = dynamic_cast<Box2DWorld*>(&environment)) return body(*box2d);
  return body(environment);
}

}  // namespace cfq::world
