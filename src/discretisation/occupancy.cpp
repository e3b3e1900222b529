#include "cfq/discretisation/occupancy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cfq::discretisation {

namespace {

using scenario::Raster;

// Two convex polygons overlap with positive area when no edge normal of either separates their projections
// by more than `slack` (separating-axis theorem; touching along an edge or a corner is no overlap).
bool overlap_with_area(const Polygon& a, const Polygon& b, double slack) {
  const auto separated_along_edges_of = [slack](const Polygon& p, const Polygon& q) {
    const std::size_t n = p.vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 edge = p.vertices[(i + 1) % n] - p.vertices[i];
      const Vec2 axis = Vec2(-edge.y(), edge.x()).normalized();
      double p_min = std::numeric_limits<double>::infinity();
      double p_max = -p_min;
      double q_min = p_min;
      double q_max = -p_min;
      for (const Vec2& v : p.vertices) {
        p_min = std::min(p_min, axis.dot(v));
        p_max = std::max(p_max, axis.dot(v));
      }
      for (const Vec2& v : q.vertices) {
        q_min = std::min(q_min, axis.dot(v));
        q_max = std::max(q_max, axis.dot(v));
      }
      if (std::min(p_max, q_max) - std::max(p_min, q_min) <= slack) return true;
    }
    return false;
  };
  return !separated_along_edges_of(a, b) && !separated_along_edges_of(b, a);
}

Rect bounding_rect(const Polygon& polygon) {
  Rect r{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
         -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Vec2& v : polygon.vertices) {
    r.xmin = std::min(r.xmin, v.x());
    r.ymin = std::min(r.ymin, v.y());
    r.xmax = std::max(r.xmax, v.x());
    r.ymax = std::max(r.ymax, v.y());
  }
  return r;
}

Polygon rect_polygon(const Rect& r) {
  return Polygon{{{r.xmin, r.ymin}, {r.xmax, r.ymin}, {r.xmax, r.ymax}, {r.xmin, r.ymax}}};
}

// A raster with a summed-area table, so that "is any pixel set in this window" costs four lookups.
class RasterIndex {
 public:
  explicit RasterIndex(const Raster& raster)
      : raster_(raster), sums_((raster.width + 1) * std::size_t(raster.height + 1), 0) {
    const std::size_t stride = raster.width + 1;
    for (int row = 0; row < raster.height; ++row) {
      for (int col = 0; col < raster.width; ++col) {
        sums_[(row + 1) * stride + col + 1] = raster.occupied[std::size_t(row) * raster.width + col] +
                                              sums_[row * stride + col + 1] +
                                              sums_[(row + 1) * stride + col] - sums_[row * stride + col];
      }
    }
  }

  // Whether an obstacle overlaps the rectangle with positive area (`slack` in metres absorbs rounding).
  [[nodiscard]] bool overlaps(const Rect& r, double slack) const {
    const double res = raster_.resolution;
    const Rect e = raster_.extent();
    if (raster_.outside_set && (r.xmin < e.xmin - slack || r.xmax > e.xmax + slack ||
                                r.ymin < e.ymin - slack || r.ymax > e.ymax + slack)) {
      return true;
    }
    const int c0 = std::max(0, static_cast<int>(std::floor((r.xmin - raster_.origin.x() + slack) / res)));
    const int c1 = std::min(raster_.width - 1,
                            static_cast<int>(std::ceil((r.xmax - raster_.origin.x() - slack) / res)) - 1);
    const int r0 = std::max(0, static_cast<int>(std::floor((r.ymin - raster_.origin.y() + slack) / res)));
    const int r1 = std::min(raster_.height - 1,
                            static_cast<int>(std::ceil((r.ymax - raster_.origin.y() - slack) / res)) - 1);
    if (c0 > c1 || r0 > r1) return false;
    return count(c0, r0, c1, r1) > 0;
  }

  // The same for a convex polygon: pixels set in its bounding box, each tested against the polygon.
  [[nodiscard]] bool overlaps(const Polygon& polygon, double slack) const {
    const Rect box = bounding_rect(polygon);
    if (!overlaps(box, slack)) return false;
    const double res = raster_.resolution;
    const Rect e = raster_.extent();
    if (raster_.outside_set) {
      for (const Rect& outside : {Rect{e.xmin - 1e9, e.ymin - 1e9, e.xmin, e.ymax + 1e9},
                                  Rect{e.xmax, e.ymin - 1e9, e.xmax + 1e9, e.ymax + 1e9},
                                  Rect{e.xmin - 1e9, e.ymin - 1e9, e.xmax + 1e9, e.ymin},
                                  Rect{e.xmin - 1e9, e.ymax, e.xmax + 1e9, e.ymax + 1e9}}) {
        if (overlap_with_area(polygon, rect_polygon(outside), slack)) return true;
      }
    }
    const int c0 = std::max(0, static_cast<int>(std::floor((box.xmin - raster_.origin.x()) / res)));
    const int c1 =
        std::min(raster_.width - 1, static_cast<int>(std::floor((box.xmax - raster_.origin.x()) / res)));
    const int r0 = std::max(0, static_cast<int>(std::floor((box.ymin - raster_.origin.y()) / res)));
    const int r1 =
        std::min(raster_.height - 1, static_cast<int>(std::floor((box.ymax - raster_.origin.y()) / res)));
    for (int row = r0; row <= r1; ++row) {
      for (int col = c0; col <= c1; ++col) {
        if (raster_.occupied[std::size_t(row) * raster_.width + col] == 0) continue;
        const Rect pixel{raster_.origin.x() + col * res, raster_.origin.y() + row * res,
                         raster_.origin.x() + (col + 1) * res, raster_.origin.y() + (row + 1) * res};
        if (overlap_with_area(polygon, rect_polygon(pixel), slack)) return true;
      }
    }
    return false;
  }

 private:
  [[nodiscard]] long long count(int c0, int r0, int c1, int r1) const {
    const std::size_t stride = raster_.width + 1;
    return static_cast<long long>(sums_[(r1 + 1) * stride + c1 + 1]) - sums_[r0 * stride + c1 + 1] -
           sums_[(r1 + 1) * stride + c0] + sums_[r0 * stride + c0];
  }

  const Raster& raster_;
  std::vector<std::int32_t> sums_;
};

std::vector<std::uint8_t> free_by_centre(const Lattice& lattice, const scenario::WorldConfig& world) {
  std::vector<std::uint8_t> free(lattice.num_cells());
  for (int cell = 0; cell < lattice.num_cells(); ++cell)
    free[cell] = world.occupied(lattice.centre(cell)) ? 0 : 1;
  return free;
}

std::vector<std::uint8_t> free_by_any_overlap(const Lattice& lattice, const scenario::WorldConfig& world) {
  // Overlaps thinner than a millionth of a cell are rounding, not obstacles (walls drawn on cell lines).
  const double slack = 1e-6 * lattice.step_length();
  std::vector<RasterIndex> rasters;
  for (const Raster* raster : world.rasters()) {
    if (raster != nullptr) rasters.emplace_back(*raster);
  }
  std::vector<Rect> wall_boxes;
  for (const Polygon& wall : world.walls) wall_boxes.push_back(bounding_rect(wall));
  const bool square = lattice.kind() != LatticeKind::hex6;
  std::vector<std::uint8_t> free(lattice.num_cells(), 1);
  for (int cell = 0; cell < lattice.num_cells(); ++cell) {
    const Polygon shape = lattice.polygon(cell);
    const Rect box = bounding_rect(shape);
    bool blocked = false;
    for (std::size_t w = 0; w < world.walls.size() && !blocked; ++w) {
      const Rect& wb = wall_boxes[w];
      if (wb.xmax <= box.xmin || wb.xmin >= box.xmax || wb.ymax <= box.ymin || wb.ymin >= box.ymax) continue;
      blocked = overlap_with_area(shape, world.walls[w], slack);
    }
    for (std::size_t r = 0; r < rasters.size() && !blocked; ++r)
      blocked = square ? rasters[r].overlaps(box, slack) : rasters[r].overlaps(shape, slack);
    free[cell] = blocked ? 0 : 1;
  }
  return free;
}

}  // namespace

std::vector<std::uint8_t> free_cells(const Lattice& lattice, const scenario::WorldConfig& world) {
  return world.occupancy == scenario::OccupancyRule::centre ? free_by_centre(lattice, world)
                                                            : free_by_any_overlap(lattice, world);
}

}  // namespace cfq::discretisation
