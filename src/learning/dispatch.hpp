// Calls `body` with the environment as its concrete backend type, so that episode loops written as templates
// call the final backends' step() directly (inlined, devirtualised) in the hot loop.
#pragma once

#include "cfq/world/box2d_world.hpp"
#include "cfq/world/grid_world.hpp"

namespace cfq::learning {

template <class Body>
decltype(auto) dispatch(world::Environment& environment, Body&& body) {
  if (auto* grid = dynamic_cast<world::GridWorld*>(&environment)) return body(*grid);
  if (auto* box2d = dynamic_cast<world::Box2DWorld*>(&environment)) return body(*box2d);
  return body(environment);
}

}  // namespace cfq::learning
