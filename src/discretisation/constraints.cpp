#include "cfq/discretisation/constraints.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

namespace cfq::discretisation {

namespace {

void offend(ConstraintCheck& check, int state, std::string what) {
  check.holds = false;
  if (check.offending_states.empty() || check.offending_states.back() != state)
    check.offending_states.push_back(state);
  if (check.offenders.size() < max_offenders_listed) check.offenders.push_back(std::move(what));
}

std::string cell_name(const Lattice& lattice, int cell) {
  return "s(" + std::to_string(lattice.col_of(cell)) + "," + std::to_string(lattice.row_of(cell)) + ")";
}

std::string macro_name(int m) {
  std::string name(1,
                   'm');  // built in two steps: GCC 12 warns falsely (-Wrestrict) on "m" + std::to_string(m)
  name += std::to_string(m);
  return name;
}

// atan2 of cross and dot: accurate near 0, where acos of the dot product loses half the digits.
double angle_between(const Vec2& a, const Vec2& b) {
  return std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
}

// Each neighbour needs an action of its own (the paper: for every neighbour s' some action makes s' the most
// likely successor), so the neighbours and their admissible actions must admit a matching that covers every
// neighbour.
bool has_complete_matching(const std::vector<std::vector<int>>& admissible, int num_actions) {
  std::vector<int> owner(num_actions, -1);
  const auto augment = [&](auto&& self, int neighbour, std::vector<char>& seen) -> bool {
    for (const int a : admissible[neighbour]) {
      if (seen[a]) continue;
      seen[a] = 1;
      if (owner[a] < 0 || self(self, owner[a], seen)) {
        owner[a] = neighbour;
        return true;
      }
    }
    return false;
  };
  for (int n = 0; n < static_cast<int>(admissible.size()); ++n) {
    std::vector<char> seen(num_actions, 0);
    if (!augment(augment, n, seen)) return false;
  }
  return true;
}

LevelReport check_cells(const Lattice& lattice, const FreeSpace& free_space) {
  LevelReport report;
  report.level = "S";
  report.states = lattice.num_cells();
  report.free_states = free_space.free_count();
  const double tolerance = 1e-9;
  for (int cell = 0; cell < lattice.num_cells(); ++cell) {
    const std::vector<int> neighbours = lattice.neighbours(cell);
    report.max_neighbours = std::max<int>(report.max_neighbours, static_cast<int>(neighbours.size()));
    for (int a = 0; a < lattice.num_actions(); ++a) {
      const int n = lattice.neighbour(cell, a);
      if (n < 0) continue;
      if (angle_between(lattice.centre(n) - lattice.centre(cell), lattice.action_direction(a)) > tolerance) {
        offend(report.c3, cell,
               cell_name(lattice, cell) + " -> " + cell_name(lattice, n) + ": action " +
                   std::string(lattice.action_name(a)) + " does not point to it");
      }
      const int target = free_space.move_target(cell, a);
      if (target >= 0 && target != n)
        offend(report.c2, cell, cell_name(lattice, cell) + " moves to a non-neighbour");
    }
  }
  report.c1.summary = std::string("every cell is a convex ") +
                      (lattice.kind() == LatticeKind::hex6 ? "hexagon" : "rectangle") + " of the lattice";
  report.c2.summary = "a move reaches one of the " + std::to_string(report.max_neighbours) +
                      " lattice neighbours (structural; the sampled part is cfq check --sample N)";
  if (report.max_neighbours > lattice.num_actions()) {
    offend(report.c3, -1,
           "a cell has " + std::to_string(report.max_neighbours) + " neighbours for " +
               std::to_string(lattice.num_actions()) + " actions");
  }
  report.c3.summary = "|A| = " + std::to_string(lattice.num_actions()) +
                      " >= " + std::to_string(report.max_neighbours) +
                      " neighbours, each neighbour along its own action";
  return report;
}

// C1, first half (Section 2.2: the states mapped to one discrete state form a compact, i.e. convex, set):
// walls are no states of X, so a macro-state is convex when no free cell of another macro-state lies inside
// the convex hull of its free cells, by more than convexity_margin of a cell (the border of two regions
// drawn in cells steps across a doorway). Rectangles of cells hold it, and so do rooms at any angle.
bool is_compact(const Lattice& lattice, const FreeSpace& free_space, const MacroStates& macro, int m,
                const std::vector<int>& cells, std::string& why) {
  std::vector<Vec2> centres;
  for (const int c : cells) {
    if (free_space.is_free(c)) centres.push_back(lattice.centre(c));
  }
  const Polygon hull = scenario::convex_hull(std::move(centres));
  if (hull.vertices.size() < 3) return true;
  // The cells that can lie inside the hull: its bounding box in lattice rows and columns, one more each way.
  const CellBox box = bounding_box(lattice, cells);
  const double margin = convexity_margin * lattice.step_length();
  for (int row = std::max(0, box.row_min - 1); row <= std::min(lattice.rows() - 1, box.row_max + 1); ++row) {
    for (int col = std::max(0, box.col_min - 1); col <= std::min(lattice.cols() - 1, box.col_max + 1);
         ++col) {
      const int cell = lattice.index(col, row);
      if (!free_space.is_free(cell) || macro.of(cell) == m) continue;
      if (!scenario::strictly_inside_convex(hull, lattice.centre(cell), margin)) continue;
      why = "not convex: " + cell_name(lattice, cell) + " of m" + std::to_string(macro.of(cell)) +
            " lies inside the convex hull of its free cells";
      return false;
    }
  }
  return true;
}

// C1, second half: the free cells of each macro-state are connected by moves that stay inside it. Counts the
// components of every macro-state in one pass over the lattice.
std::vector<int> count_components(const FreeSpace& free_space, const MacroStates& macro) {
  std::vector<int> components(macro.count(), 0);
  std::vector<char> visited(free_space.num_cells(), 0);
  std::vector<int> stack;
  for (int start = 0; start < free_space.num_cells(); ++start) {
    const int m = macro.of(start);
    if (m < 0 || !free_space.is_free(start) || visited[start]) continue;
    ++components[m];
    visited[start] = 1;
    stack.assign(1, start);
    while (!stack.empty()) {
      const int cell = stack.back();
      stack.pop_back();
      for (int a = 0; a < free_space.num_actions(); ++a) {
        const int next = free_space.move_target(cell, a);
        if (next < 0 || visited[next] || macro.of(next) != m) continue;
        visited[next] = 1;
        stack.push_back(next);
      }
    }
  }
  return components;
}

}  // namespace

LevelReport check_macro_level(const Lattice& lattice, const FreeSpace& free_space, const MacroStates& macro) {
  LevelReport report;
  report.level = "M";
  report.states = macro.count();
  const std::vector<std::vector<int>> cells = macro.cells_of_each();

  // Neighbouring macro-states, and for each pair the mean position of the neighbour's cells reached by one
  // move (its border; a cell counted once per move that reaches it).
  struct Border {
    Vec2 sum = Vec2::Zero();
    long long count = 0;
  };
  std::vector<std::map<int, Border>> border(macro.count());
  std::vector<Vec2> centroid(macro.count(), Vec2::Zero());
  std::vector<int> free_cells(macro.count(), 0);
  for (int cell = 0; cell < lattice.num_cells(); ++cell) {
    const int m = macro.of(cell);
    if (m < 0 || !free_space.is_free(cell)) continue;
    centroid[m] += lattice.centre(cell);
    ++free_cells[m];
    for (int a = 0; a < lattice.num_actions(); ++a) {
      const int next = free_space.move_target(cell, a);
      if (next < 0 || macro.of(next) == m) continue;
      Border& b = border[m][macro.of(next)];
      b.sum += lattice.centre(next);
      ++b.count;
    }
  }

  const std::vector<int> components_of = count_components(free_space, macro);
  int pairs = 0;
  for (int m = 0; m < macro.count(); ++m) {
    if (free_cells[m] == 0) continue;
    ++report.free_states;
    centroid[m] /= free_cells[m];
    std::string why;
    if (!is_compact(lattice, free_space, macro, m, cells[m], why))
      offend(report.c1, m, macro_name(m) + ": " + why);
    const int components = components_of[m];
    if (components > 1) {
      offend(report.c1, m,
             macro_name(m) + ": its free cells are split into " + std::to_string(components) + " parts");
    }

    const int k = static_cast<int>(border[m].size());
    pairs += k;
    report.max_neighbours = std::max(report.max_neighbours, k);
    if (k > lattice.num_actions()) {
      offend(report.c3, m,
             macro_name(m) + ": " + std::to_string(k) + " neighbours for " +
                 std::to_string(lattice.num_actions()) + " actions");
      continue;
    }
    // The actions that can lead into the neighbour: those less than one action spacing from the direction
    // from m's centroid to the neighbour's border, i.e. the two actions that bracket that direction. (The
    // nearest action alone is too strict for macro-states: a doorway near a corner of m is reached by a
    // diagonal as well.)
    std::vector<std::vector<int>> admissible;
    for (const auto& [neighbour, side] : border[m]) {
      const Vec2 target = side.sum / static_cast<double>(side.count);
      std::vector<int> actions;
      for (int a = 0; a < lattice.num_actions(); ++a) {
        if (angle_between(target - centroid[m], lattice.action_direction(a)) <
            2.0 * lattice.half_action_spacing()) {
          actions.push_back(a);
        }
      }
      admissible.push_back(std::move(actions));
    }
    if (!has_complete_matching(admissible, lattice.num_actions())) {
      offend(report.c3, m,
             macro_name(m) + ": its " + std::to_string(k) +
                 " neighbours cannot each have an action of their own");
    }
  }
  report.c1.summary =
      "each macro-state's free cells are connected and no other macro-state's lie inside their convex hull";
  report.c2.summary =
      std::to_string(pairs / 2) +
      " neighbouring pairs; an S move crosses only into a neighbouring macro-state (structural)";
  report.c3.summary =
      "|A| = " + std::to_string(lattice.num_actions()) + " >= " + std::to_string(report.max_neighbours) +
      " neighbours, each neighbour with its own action less than " +
      std::to_string(
          static_cast<int>(std::lround(2.0 * lattice.half_action_spacing() * 180.0 / std::numbers::pi))) +
      " degrees";
  return report;
}

namespace {

void print_check(std::ostringstream& out, const char* name, const ConstraintCheck& check) {
  out << "  " << name << ": " << (check.holds ? "holds" : "violated") << " (" << check.summary << ")\n";
  for (const std::string& offender : check.offenders) out << "      " << offender << "\n";
}

void print_level(std::ostringstream& out, const LevelReport& level) {
  out << level.level << ": " << level.states << " states, " << level.free_states
      << " with free cells, at most " << level.max_neighbours << " neighbours\n";
  print_check(out, "C1 compactness", level.c1);
  print_check(out, "C2 neighbour-only transitions", level.c2);
  print_check(out, "C3 an action for every neighbour", level.c3);
}

}  // namespace

ConstraintReport check_constraints(const Lattice& lattice, const FreeSpace& free_space,
                                   const MacroStates& macro_states) {
  ConstraintReport report;
  report.num_actions = lattice.num_actions();
  report.s = check_cells(lattice, free_space);
  report.m = check_macro_level(lattice, free_space, macro_states);
  return report;
}

std::string to_text(const LevelReport& level) {
  std::ostringstream out;
  print_level(out, level);
  return out.str();
}

std::string to_text(const ConstraintReport& report) {
  std::ostringstream out;
  out << "|A| = " << report.num_actions << "\n";
  print_level(out, report.s);
  print_level(out, report.m);
  out << (report.all_hold() ? "all constraints hold" : "some constraints are violated") << "\n";
  return out.str();
}

}  // namespace cfq::discretisation
