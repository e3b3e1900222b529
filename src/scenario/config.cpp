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

double WorldConfig::clearance(const Vec2& p) const {
  double best =
      std::min({p.x() - bounds.xmin, bounds.xmax - p.x(), p.y() - bounds.ymin, bounds.ymax - p.y()});
  for (const Polygon& wall : walls) best = std::min(best, wall.distance(p));
  if (raster) {
    // Only raster cells within `best` can be nearer: scan that window.
    const double res = raster->resolution;
    const int c0 = std::max(0, static_cast<int>(std::floor((p.x() - best - raster->origin.x()) / res)));
    const int c1 =
        std::min(raster->width - 1, static_cast<int>(std::floor((p.x() + best - raster->origin.x()) / res)));
    const int r0 = std::max(0, static_cast<int>(std::floor((p.y() - best - raster->origin.y()) / res)));
    const int r1 =
        std::min(raster->height - 1, static_cast<int>(std::floor((p.y() + best - raster->origin.y()) / res)));
    for (int row = r0; row <= r1; ++row) {
      for (int col = c0; col <= c1; ++col) {
        if (raster->occupied[static_cast<std::size_t>(row) * raster->width + col] == 0) continue;
        const Rect cell{raster->origin.x() + col * res, raster->origin.y() + row * res,
                        raster->origin.x() + (col + 1) * res, raster->origin.y() + (row + 1) * res};
        best = std::min(best, cell.distance(p));
      }
    }
  }
  return std::max(best, 0.0);
}

}  // namespace cfq::scenario
