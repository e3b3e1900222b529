#include "cfq/discretisation/lattice.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace cfq::discretisation {

namespace {

struct Offset {
  int dc;
  int dr;
};

constexpr std::array<Offset, 8> square8_offsets{
    {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}};
constexpr std::array<Offset, 4> square4_offsets{{{1, 0}, {0, 1}, {-1, 0}, {0, -1}}};
// Odd-r offset coordinates: the column offset of a diagonal neighbour depends on the row's parity.
constexpr std::array<Offset, 6> hex_even_row{{{1, 0}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}}};
constexpr std::array<Offset, 6> hex_odd_row{{{1, 0}, {1, 1}, {0, 1}, {-1, 0}, {0, -1}, {1, -1}}};

constexpr std::array<std::string_view, 8> square8_names{"E", "NE", "N", "NW", "W", "SW", "S", "SE"};
constexpr std::array<std::string_view, 4> square4_names{"E", "N", "W", "S"};
constexpr std::array<std::string_view, 6> hex_names{"E", "NE", "NW", "W", "SW", "SE"};

// In regular-lattice coordinates the hex rows are sqrt(3)/2 apart and neighbouring centres 1 apart.
constexpr double hex_row_height = std::numbers::sqrt3 / 2.0;

int actions_of(LatticeKind kind) {
  switch (kind) {
    case LatticeKind::square8:
      return 8;
    case LatticeKind::square4:
      return 4;
    case LatticeKind::hex6:
      return 6;
  }
  return 0;
}

}  // namespace

std::string_view lattice_name(LatticeKind kind) {
  switch (kind) {
    case LatticeKind::square8:
      return "square8";
    case LatticeKind::square4:
      return "square4";
    case LatticeKind::hex6:
      return "hex6";
  }
  return "?";
}

Lattice::Lattice(LatticeKind kind, const Rect& bounds, int cols, int rows)
    : kind_(kind), bounds_(bounds), cols_(cols), rows_(rows), num_actions_(actions_of(kind)) {
  // The loader refuses all of these at their keys with a location; a program that builds its own config
  // structs gets the keys' names, there being no file to point into.
  if (cols <= 0 || rows <= 0) {
    throw std::invalid_argument("discretisation.cells: must be positive in both directions, got [" +
                                std::to_string(cols) + ", " + std::to_string(rows) + "]");
  }
  if (!(bounds.width() > 0.0) || !(bounds.height() > 0.0))
    throw std::invalid_argument("world.bounds: empty (xmax must exceed xmin and ymax ymin)");
  if (static_cast<long long>(cols) * rows > scenario::max_lattice_cells) {
    throw std::invalid_argument(
        "discretisation.cells: " + std::to_string(static_cast<long long>(cols) * rows) +
        " cells exceed the limit of " + std::to_string(scenario::max_lattice_cells));
  }
  // A hex row is half a pitch wider than its cells because odd rows are shifted east.
  pitch_x_ = kind == LatticeKind::hex6 ? bounds.width() / (cols + 0.5) : bounds.width() / cols;
  pitch_y_ = bounds.height() / rows;

  neighbours_.resize(static_cast<std::size_t>(num_cells()) * num_actions_);
  for (int row = 0; row < rows_; ++row) {
    for (int col = 0; col < cols_; ++col) {
      for (int a = 0; a < num_actions_; ++a)
        neighbours_[index(col, row) * num_actions_ + a] = compute_neighbour(col, row, a);
    }
  }
  for (int a = 0; a < num_actions_; ++a) {
    Vec2 offset;
    if (kind_ == LatticeKind::hex6) {
      const double angle = a * std::numbers::pi / 3.0;
      // Regular-lattice unit vector mapped to world coordinates (exact 60 degrees when the hexagons are
      // regular).
      const Vec2 u(std::cos(angle), std::sin(angle));
      offset = Vec2(u.x() * pitch_x_, u.y() / hex_row_height * pitch_y_);
    } else {
      const Offset o = kind_ == LatticeKind::square8 ? square8_offsets[a] : square4_offsets[a];
      offset = Vec2(o.dc * pitch_x_, o.dr * pitch_y_);
    }
    directions_.push_back(offset.normalized());
  }
}

Lattice Lattice::from(const scenario::Scenario& scenario) {
  const auto& d = scenario.discretisation;
  return Lattice(d.lattice, scenario.world.bounds, d.cols, d.rows);
}

int Lattice::compute_neighbour(int col, int row, int action) const {
  Offset o{};
  switch (kind_) {
    case LatticeKind::square8:
      o = square8_offsets[action];
      break;
    case LatticeKind::square4:
      o = square4_offsets[action];
      break;
    case LatticeKind::hex6:
      o = (row % 2 == 0) ? hex_even_row[action] : hex_odd_row[action];
      break;
  }
  const int c = col + o.dc;
  const int r = row + o.dr;
  if (c < 0 || c >= cols_ || r < 0 || r >= rows_) return -1;
  return index(c, r);
}

Vec2 Lattice::to_lattice(const Vec2& p) const {
  return {(p.x() - bounds_.xmin) / pitch_x_, (p.y() - bounds_.ymin) / pitch_y_ * hex_row_height};
}

Vec2 Lattice::from_lattice(const Vec2& u) const {
  return {bounds_.xmin + u.x() * pitch_x_, bounds_.ymin + u.y() / hex_row_height * pitch_y_};
}

int Lattice::cell_of(const Vec2& p) const {
  if (!bounds_.contains(p)) return -1;
  if (kind_ != LatticeKind::hex6) {
    const int col = std::min(cols_ - 1, static_cast<int>((p.x() - bounds_.xmin) / pitch_x_));
    const int row = std::min(rows_ - 1, static_cast<int>((p.y() - bounds_.ymin) / pitch_y_));
    return index(col, row);
  }
  // Hexagons are the Voronoi cells of their centres in regular-lattice coordinates: take the nearest centre.
  const Vec2 u = to_lattice(p);
  const int row_guess = static_cast<int>(std::floor(u.y() / hex_row_height));
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int row = std::max(0, row_guess - 1); row <= std::min(rows_ - 1, row_guess + 1); ++row) {
    const double shift = 0.5 * (row % 2);
    const int col_guess = static_cast<int>(std::floor(u.x() - shift));
    for (int col = std::max(0, col_guess - 1); col <= std::min(cols_ - 1, col_guess + 1); ++col) {
      const Vec2 centre(col + 0.5 + shift, (row + 0.5) * hex_row_height);
      const double d = (u - centre).squaredNorm();
      if (d < best_distance) {
        best_distance = d;
        best = index(col, row);
      }
    }
  }
  return best;
}

Vec2 Lattice::centre(int cell) const {
  const int col = col_of(cell);
  const int row = row_of(cell);
  if (kind_ != LatticeKind::hex6) {
    return {bounds_.xmin + (col + 0.5) * pitch_x_, bounds_.ymin + (row + 0.5) * pitch_y_};
  }
  return from_lattice(Vec2(col + 0.5 + 0.5 * (row % 2), (row + 0.5) * hex_row_height));
}

Polygon Lattice::polygon(int cell) const {
  const Vec2 c = centre(cell);
  Polygon polygon;
  if (kind_ != LatticeKind::hex6) {
    const double hx = 0.5 * pitch_x_;
    const double hy = 0.5 * pitch_y_;
    polygon.vertices = {c + Vec2(-hx, -hy), c + Vec2(hx, -hy), c + Vec2(hx, hy), c + Vec2(-hx, hy)};
    return polygon;
  }
  const Vec2 u = to_lattice(c);
  const double circumradius = 1.0 / std::numbers::sqrt3;
  for (int k = 0; k < 6; ++k) {
    const double angle = std::numbers::pi / 6.0 + k * std::numbers::pi / 3.0;
    polygon.vertices.push_back(from_lattice(u + circumradius * Vec2(std::cos(angle), std::sin(angle))));
  }
  return polygon;
}

std::vector<int> Lattice::neighbours(int cell) const {
  std::vector<int> result;
  for (int a = 0; a < num_actions_; ++a) {
    if (const int n = neighbour(cell, a); n >= 0) result.push_back(n);
  }
  return result;
}

std::string_view Lattice::action_name(int action) const {
  switch (kind_) {
    case LatticeKind::square8:
      return square8_names[action];
    case LatticeKind::square4:
      return square4_names[action];
    case LatticeKind::hex6:
      return hex_names[action];
  }
  return "?";
}

double Lattice::half_action_spacing() const {
  return std::numbers::pi / num_actions_;
}

double Lattice::step_length() const {
  return pitch_x_;
}

double Lattice::cell_area() const {
  // A regular hexagon of unit pitch has area sqrt(3)/2, and the map to world coordinates scales areas by
  // pitch_x * pitch_y / (sqrt(3)/2): every lattice kind tiles one pitch_x * pitch_y rectangle per cell.
  return pitch_x_ * pitch_y_;
}

CellBox bounding_box(const Lattice& lattice, const std::vector<int>& cells) {
  if (cells.empty()) return {};
  CellBox box{lattice.cols(), -1, lattice.rows(), -1};
  for (const int c : cells) {
    box.col_min = std::min(box.col_min, lattice.col_of(c));
    box.col_max = std::max(box.col_max, lattice.col_of(c));
    box.row_min = std::min(box.row_min, lattice.row_of(c));
    box.row_max = std::max(box.row_max, lattice.row_of(c));
  }
  return box;
}

}  // namespace cfq::discretisation
