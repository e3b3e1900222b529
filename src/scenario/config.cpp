#include "cfq/scenario/config.hpp"

#include <algorithm>
#include <cmath>

namespace cfq::scenario {

bool Raster::occupied_at(const Vec2& p) const {
  const double col = std::floor((p.x() - origin.x()) / resolution);
  const double row = std::floor((p.y() - origin.y()) / resolution);
  if (col < 0 || row < 0 || col >= width || row >= height) return false;
  return occupied[static_cast<std::size_t>(row) * width + static_cast<std::size_t>(col)] != 0;
}

bool WorldConfig::occupied(const Vec2& p) const {
  if (raster && raster->occupied_at(p)) return true;
  return std::any_of(walls.begin(), walls.end(), [&p](const Polygon& wall) { return wall.contains(p); });
}

}  // namespace cfq::scenario
