// The S level of the paper (Section 2.2): a high-resolution lattice over the world bounds, the map s(x): X ->
// S, and the discrete actions, one per neighbour direction (constraint 3: |A| >= the number of neighbours).
//
// Cells are numbered row-major from the bottom row: cell = row * cols + col, y up.
// Action order, counter-clockwise from east:
//   square8: E NE N NW W SW S SE   (the paper's quadratic pattern, Figure 3)
//   square4: E N W S
//   hex6:    E NE NW W SW SE       (the hexagon pattern: pointy-top hexagons in odd-r offset coordinates,
//                                   odd rows shifted half a cell to the east, actions 60 degrees apart)
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "cfq/scenario/config.hpp"
#include "cfq/scenario/geometry.hpp"

namespace cfq::discretisation {

using scenario::LatticeKind;
using scenario::Polygon;
using scenario::Rect;
using scenario::Vec2;

class Lattice {
 public:
  // Throws std::invalid_argument when cols or rows is not positive or the bounds are empty.
  Lattice(LatticeKind kind, const Rect& bounds, int cols, int rows);
  static Lattice from(const scenario::Scenario& scenario);

  [[nodiscard]] LatticeKind kind() const { return kind_; }
  [[nodiscard]] const Rect& bounds() const { return bounds_; }
  [[nodiscard]] int cols() const { return cols_; }
  [[nodiscard]] int rows() const { return rows_; }
  [[nodiscard]] int num_cells() const { return cols_ * rows_; }
  [[nodiscard]] int num_actions() const { return num_actions_; }

  [[nodiscard]] int index(int col, int row) const { return row * cols_ + col; }
  [[nodiscard]] int col_of(int cell) const { return cell % cols_; }
  [[nodiscard]] int row_of(int cell) const { return cell / cols_; }

  // s(x): the cell containing p, or -1 outside the bounds. Square cells are half-open, closed on the far
  // bounds.
  [[nodiscard]] int cell_of(const Vec2& p) const;
  [[nodiscard]] Vec2 centre(int cell) const;
  // The cell's region (for hex6, the whole hexagon; cells on the border are clipped by the bounds in s(x)).
  [[nodiscard]] Polygon polygon(int cell) const;

  // The neighbour in the direction of `action`, or -1 past the border.
  [[nodiscard]] int neighbour(int cell, int action) const {
    return neighbours_[cell * num_actions_ + action];
  }
  [[nodiscard]] std::vector<int> neighbours(int cell) const;
  // The unit vector of an action in world coordinates: the direction from a cell's centre to that
  // neighbour's.
  [[nodiscard]] const Vec2& action_direction(int action) const { return directions_[action]; }
  [[nodiscard]] const std::vector<Vec2>& action_directions() const { return directions_; }
  [[nodiscard]] std::string_view action_name(int action) const;
  // Half the angle between two adjacent action directions.
  [[nodiscard]] double half_action_spacing() const;
  // Distance between the centres of two cells neighbouring along the first action (east): the nominal step.
  [[nodiscard]] double step_length() const;
  [[nodiscard]] double cell_area() const;

 private:
  [[nodiscard]] Vec2 to_lattice(const Vec2& p) const;    // hex6: world -> regular-lattice coordinates
  [[nodiscard]] Vec2 from_lattice(const Vec2& u) const;  // hex6: the inverse
  [[nodiscard]] int compute_neighbour(int col, int row, int action) const;

  LatticeKind kind_;
  Rect bounds_;
  int cols_;
  int rows_;
  int num_actions_;
  double pitch_x_;  // square: cell width; hex: horizontal distance between centres in a row
  double pitch_y_;  // square: cell height; hex: vertical distance between rows
  std::vector<int> neighbours_;
  std::vector<Vec2> directions_;
};

[[nodiscard]] std::string_view lattice_name(LatticeKind kind);

// The smallest range of columns and rows (inclusive) holding a set of cells, in lattice coordinates.
struct CellBox {
  int col_min = 0;
  int col_max = -1;
  int row_min = 0;
  int row_max = -1;

  [[nodiscard]] int cols() const { return col_max - col_min + 1; }
  [[nodiscard]] int rows() const { return row_max - row_min + 1; }
};
[[nodiscard]] CellBox bounding_box(const Lattice& lattice, const std::vector<int>& cells);

}  // namespace cfq::discretisation
