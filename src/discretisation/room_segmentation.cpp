#include "cfq/discretisation/room_segmentation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <queue>

#include "cfq/discretisation/constraints.hpp"
#include "cfq/discretisation/macro_states.hpp"

namespace cfq::discretisation {

namespace {

// A room core is at least this large (m^2; the benchmark's specks are under a square metre) ...
constexpr double min_room_area = 1.0;
// ... and its clearance rises at least this far (m) above the level at which it parts from its neighbours:
// a doorway, not a dent in a wall or a chair.
constexpr double min_persistence = 0.15;
// The clearance levels are tried in steps of this fraction of a cell.
constexpr double level_step = 0.5;
// A piece is cut while it is this many times longer than wide and holds a quarter of a share or more (a
// corridor into segments); a piece that is not convex among its neighbours (C1) is cut by the repair.
constexpr double max_elongation = 3.0;
// Pieces merged into a neighbour must leave the union filling this share of its convex hull at least.
constexpr double min_solidity = 0.75;
// A piece has axes of its own (cuts along them are tried) when it is this much longer than wide.
constexpr double clear_axis = 1.3;
constexpr double elongated_share = 0.25;
// Each side of a cut keeps at least this fraction of the piece.
constexpr double min_side = 0.1;
// A cut's score: the moves that cross it, over the most that cross any cut of the piece, plus this weight
// times the imbalance of the two sides.
constexpr double imbalance_weight = 0.6;
// A cut for convexity is scored by the hull area its sides leave, plus these weights times its crossing and
// its imbalance.
constexpr double convexity_crossing_weight = 0.3;
constexpr double convexity_imbalance_weight = 0.2;
// Pieces under this fraction of a share are merged into a neighbour where the union stays convex.
constexpr double sliver_share = 0.2;
// C1/C3 repair rounds, and the growth past the target they may reach.
constexpr int max_repair_rounds = 24;
constexpr double max_growth = 4.0;
// Cut positions tried per orientation (quantiles of the cells' projections).
constexpr int cut_positions = 48;

using Piece = std::vector<int>;  // free cells, ascending

class Segmenter {
 public:
  Segmenter(const Lattice& lattice, const FreeSpace& free_space, int target)
      : lattice_(lattice),
        free_space_(free_space),
        clearance_(clearance(lattice, free_space)),
        mark_(lattice.num_cells(), 0),
        share_(static_cast<double>(free_space.free_count()) / target) {}

  [[nodiscard]] double share() const { return share_; }

  // Step 1: the rooms, every free cell in one.
  [[nodiscard]] std::vector<Piece> rooms() {
    std::vector<Piece> cores = find_cores();
    return grow(cores);
  }

  // Step 2a: each piece cut until it is convex enough and not too long.
  [[nodiscard]] std::vector<Piece> cut_all(const std::vector<Piece>& pieces) {
    std::vector<Piece> pending = pieces;
    std::vector<Piece> done;
    while (!pending.empty()) {
      Piece piece = std::move(pending.back());
      pending.pop_back();
      if (!needs_cut(piece)) {
        done.push_back(std::move(piece));
        continue;
      }
      std::vector<Piece> parts = cut(piece);
      if (parts.size() < 2) {
        done.push_back(std::move(piece));
        continue;
      }
      for (Piece& p : parts) pending.push_back(std::move(p));
    }
    return done;
  }

  // Step 2b: the largest pieces halved until there are `target` (never fewer pieces than rooms: a doorway is
  // never merged away).
  [[nodiscard]] std::vector<Piece> cut_to(std::vector<Piece> pieces, int target) {
    const auto smaller = [](const Piece& a, const Piece& b) {
      return a.size() != b.size() ? a.size() < b.size() : a.front() > b.front();
    };
    std::priority_queue<Piece, std::vector<Piece>, decltype(smaller)> queue(smaller, std::move(pieces));
    std::vector<Piece> uncuttable;
    while (!queue.empty() && static_cast<int>(queue.size() + uncuttable.size()) < target) {
      Piece largest = queue.top();
      queue.pop();
      std::vector<Piece> parts = cut(largest);
      if (parts.size() < 2) {
        uncuttable.push_back(std::move(largest));
        continue;
      }
      for (Piece& p : parts) queue.push(std::move(p));
    }
    while (!queue.empty()) {
      uncuttable.push_back(queue.top());
      queue.pop();
    }
    return uncuttable;
  }

  // A piece cut once at its best line (its parts each connected); the piece itself when no line fits.
  // What a cut is for: halving a piece (its size, its length, its neighbours) or making it convex.
  enum class Aim { halve, convexity };

  [[nodiscard]] std::vector<Piece> cut(const Piece& piece, Aim aim = Aim::halve) {
    const std::optional<std::vector<Piece>> sides = best_cut(piece, aim);
    if (!sides) return {piece};
    std::vector<Piece> parts;
    for (const Piece& side : *sides) {
      for (Piece& component : components(side)) parts.push_back(std::move(component));
    }
    return parts;
  }

  // The connected parts of a set of free cells, by moves that stay inside it.
  [[nodiscard]] std::vector<Piece> components(const Piece& cells) {
    const int stamp = next_stamp();
    for (const int c : cells) mark_[c] = stamp;
    const int visited = next_stamp();
    std::vector<Piece> parts;
    std::vector<int> stack;
    for (const int start : cells) {
      if (mark_[start] != stamp) continue;
      Piece part;
      mark_[start] = visited;
      stack.assign(1, start);
      while (!stack.empty()) {
        const int cell = stack.back();
        stack.pop_back();
        part.push_back(cell);
        for (int a = 0; a < free_space_.num_actions(); ++a) {
          const int next = free_space_.move_target(cell, a);
          if (next < 0 || mark_[next] != stamp) continue;
          mark_[next] = visited;
          stack.push_back(next);
        }
      }
      std::sort(part.begin(), part.end());
      parts.push_back(std::move(part));
    }
    return parts;
  }

  // The share of its convex hull (grown by half a cell all round, Steiner's formula) that a piece's cells
  // fill: 1 for a rectangle or a rotated room, about 0.86 for an L of arms half as wide as long.
  [[nodiscard]] double solidity(const Piece& piece) const {
    return std::min(1.0, static_cast<double>(piece.size()) * lattice_.cell_area() / hull_area(piece));
  }

  // The area of a piece's convex hull grown by half a cell all round.
  [[nodiscard]] double hull_area(const Piece& piece) const {
    if (piece.size() < 3) return static_cast<double>(piece.size()) * lattice_.cell_area();
    std::vector<Vec2> centres;
    centres.reserve(piece.size());
    for (const int c : piece) centres.push_back(lattice_.centre(c));
    const Polygon hull = scenario::convex_hull(std::move(centres));
    const double r = 0.5 * lattice_.step_length();
    double perimeter = 0.0;
    for (std::size_t i = 0; i < hull.vertices.size(); ++i)
      perimeter += (hull.vertices[(i + 1) % hull.vertices.size()] - hull.vertices[i]).norm();
    return std::abs(hull.signed_area()) + perimeter * r + std::numbers::pi * r * r;
  }

 private:
  int next_stamp() { return ++stamp_; }

  [[nodiscard]] bool needs_cut(const Piece& piece) const {
    const double size = static_cast<double>(piece.size());
    if (size < 8.0) return false;
    return size >= elongated_share * share_ && elongation(piece) > max_elongation;
  }

  // The second moments of a piece's cell centres about their mean.
  struct Moments {
    double xx = 0.0, yy = 0.0, xy = 0.0;
  };
  [[nodiscard]] Moments moments(const Piece& piece) const {
    Vec2 mean = Vec2::Zero();
    for (const int c : piece) mean += lattice_.centre(c);
    mean /= static_cast<double>(piece.size());
    Moments m;
    for (const int c : piece) {
      const Vec2 d = lattice_.centre(c) - mean;
      m.xx += d.x() * d.x();
      m.yy += d.y() * d.y();
      m.xy += d.x() * d.y();
    }
    return m;
  }

  // The ratio of the principal axes of a piece's cells.
  [[nodiscard]] double elongation(const Piece& piece) const {
    const Moments m = moments(piece);
    const double t = 0.5 * (m.xx + m.yy);
    const double r = std::sqrt(0.25 * (m.xx - m.yy) * (m.xx - m.yy) + m.xy * m.xy);
    const double small = std::max(t - r, 1e-12);
    return std::sqrt((t + r) / small);
  }

  [[nodiscard]] double principal_angle(const Piece& piece) const {
    const Moments m = moments(piece);
    return 0.5 * std::atan2(2.0 * m.xy, m.xx - m.yy);
  }

  // The two sides of the cheapest straight cut of a piece, over eight orientations and the piece's own axes.
  [[nodiscard]] std::optional<std::vector<Piece>> best_cut(const Piece& piece, Aim aim) {
    const std::size_t n = piece.size();
    if (n < 4) return std::nullopt;
    // Along the lattice, and along the piece's own axes where it has them (a rotated building's walls).
    std::vector<double> angles{0.0, 0.5 * std::numbers::pi};
    if (elongation(piece) >= clear_axis) {
      const double axis = principal_angle(piece);
      angles.push_back(axis);
      angles.push_back(axis + 0.5 * std::numbers::pi);
    }
    const int stamp = next_stamp();
    for (const int c : piece) mark_[c] = stamp;

    struct Candidate {
      double angle = 0.0;
      double at = 0.0;
      double crossing = 0.0;
      double imbalance = 0.0;
    };
    std::vector<Candidate> candidates;
    double most_crossing = 0.0;
    std::vector<double> projection(n);
    std::vector<double> sorted(n);
    for (const double angle : angles) {
      const Vec2 normal(std::cos(angle), std::sin(angle));
      for (std::size_t i = 0; i < n; ++i) projection[i] = lattice_.centre(piece[i]).dot(normal);
      sorted = projection;
      std::sort(sorted.begin(), sorted.end());
      // Thresholds at quantiles, each between two distinct projections.
      std::vector<double> at;
      for (int q = 1; q < cut_positions; ++q) {
        const std::size_t i = std::clamp<std::size_t>(n * q / cut_positions, 1, n - 1);
        if (sorted[i] - sorted[i - 1] < 1e-9) continue;
        const double threshold = 0.5 * (sorted[i] + sorted[i - 1]);
        if (at.empty() || threshold > at.back() + 1e-9) at.push_back(threshold);
      }
      if (at.empty()) continue;
      // Moves across each threshold, by a difference array over the thresholds a move spans.
      std::vector<double> diff(at.size() + 1, 0.0);
      for (std::size_t i = 0; i < n; ++i) {
        const int cell = piece[i];
        for (int a = 0; a < free_space_.num_actions(); ++a) {
          const int next = free_space_.move_target(cell, a);
          if (next < 0 || next < cell || mark_[next] != stamp) continue;  // each pair once
          const double p = projection[i];
          const double q = lattice_.centre(next).dot(normal);
          const double lo = std::min(p, q);
          const double hi = std::max(p, q);
          const auto first = std::upper_bound(at.begin(), at.end(), lo) - at.begin();
          const auto last = std::lower_bound(at.begin(), at.end(), hi) - at.begin();
          if (first < last) {
            diff[first] += 1.0;
            diff[last] -= 1.0;
          }
        }
      }
      double running = 0.0;
      for (std::size_t t = 0; t < at.size(); ++t) {
        running += diff[t];
        const auto below =
            static_cast<double>(std::lower_bound(sorted.begin(), sorted.end(), at[t]) - sorted.begin());
        const double side = std::min(below, static_cast<double>(n) - below);
        if (side < min_side * static_cast<double>(n)) continue;
        candidates.push_back({angle, at[t], running, std::abs(2.0 * below - static_cast<double>(n)) / n});
        most_crossing = std::max(most_crossing, running);
      }
    }
    if (candidates.empty()) return std::nullopt;
    const Candidate* best = nullptr;
    double best_score = std::numeric_limits<double>::infinity();
    // For convexity, the area the two sides leave of their hulls, over what the piece leaves of its own: low
    // where the cut runs from a reflex corner.
    const double cells_area = static_cast<double>(n) * lattice_.cell_area();
    const double deficit = std::max(hull_area(piece) - cells_area, 1e-9);
    for (const Candidate& c : candidates) {
      double score =
          (most_crossing > 0.0 ? c.crossing / most_crossing : 0.0) + imbalance_weight * c.imbalance;
      if (aim == Aim::convexity) {
        const Vec2 normal(std::cos(c.angle), std::sin(c.angle));
        std::array<Piece, 2> sides;
        for (const int cell : piece) sides[lattice_.centre(cell).dot(normal) < c.at ? 0 : 1].push_back(cell);
        const double left = hull_area(sides[0]) + hull_area(sides[1]) - cells_area;
        score = left / deficit +
                convexity_crossing_weight * (most_crossing > 0.0 ? c.crossing / most_crossing : 0.0) +
                convexity_imbalance_weight * c.imbalance;
      }
      if (score < best_score - 1e-12) {
        best_score = score;
        best = &c;
      }
    }
    const Vec2 normal(std::cos(best->angle), std::sin(best->angle));
    std::vector<Piece> sides(2);
    for (const int c : piece) sides[lattice_.centre(c).dot(normal) < best->at ? 0 : 1].push_back(c);
    return sides;
  }

  // Room cores: the free space examined at rising clearance levels, a region kept whole until it parts into
  // two or more regions that stand out.
  [[nodiscard]] std::vector<Piece> find_cores() {
    const double cell_area = lattice_.cell_area();
    const auto min_cells = static_cast<std::size_t>(std::max(4.0, std::ceil(min_room_area / cell_area)));
    const double step = level_step * lattice_.step_length();
    std::vector<Piece> cores;
    Piece all;
    for (int c = 0; c < free_space_.num_cells(); ++c) {
      if (free_space_.is_free(c)) all.push_back(c);
    }
    struct Pending {
      Piece cells;
      double level;
    };
    std::vector<Pending> pending;
    for (Piece& part : components(all)) pending.push_back({std::move(part), 0.0});
    while (!pending.empty()) {
      Pending region = std::move(pending.back());
      pending.pop_back();
      for (double level = region.level + step;; level += step) {
        Piece above;
        for (const int c : region.cells) {
          if (clearance_[c] > level) above.push_back(c);
        }
        std::vector<Piece> standing;
        for (Piece& part : components(above)) {
          double peak = 0.0;
          for (const int c : part) peak = std::max(peak, clearance_[c]);
          if (part.size() >= min_cells && peak - level >= min_persistence)
            standing.push_back(std::move(part));
        }
        if (standing.size() >= 2) {
          for (Piece& part : standing) pending.push_back({std::move(part), level});
          break;
        }
        if (standing.empty()) {
          cores.push_back(std::move(region.cells));
          break;
        }
        region.cells = std::move(standing.front());  // the fringe left out at this level never parts again
      }
    }
    return cores;
  }

  // Every free cell to the core nearest along shortest paths (Dijkstra from all cores at once; ties go to the
  // lower core): the borders between rooms fall in their doorways.
  [[nodiscard]] std::vector<Piece> grow(const std::vector<Piece>& cores) const {
    const int n = free_space_.num_cells();
    std::vector<int> label(n, -1);
    std::vector<double> distance(n, std::numeric_limits<double>::infinity());
    using Entry = std::tuple<double, int, int>;  // distance, core, cell
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    for (int k = 0; k < static_cast<int>(cores.size()); ++k) {
      for (const int c : cores[k]) {
        distance[c] = 0.0;
        queue.emplace(0.0, k, c);
      }
    }
    std::vector<double> length(free_space_.num_actions());
    const int middle = lattice_.index(lattice_.cols() / 2, lattice_.rows() / 2);
    for (int a = 0; a < free_space_.num_actions(); ++a) {
      const int next = lattice_.neighbour(middle, a);
      length[a] =
          next < 0 ? lattice_.step_length() : (lattice_.centre(next) - lattice_.centre(middle)).norm();
    }
    while (!queue.empty()) {
      const auto [d, k, cell] = queue.top();
      queue.pop();
      if (label[cell] >= 0) continue;
      label[cell] = k;
      for (int a = 0; a < free_space_.num_actions(); ++a) {
        const int next = free_space_.move_target(cell, a);
        if (next < 0 || label[next] >= 0) continue;
        const double nd = d + length[a];
        if (nd < distance[next]) {
          distance[next] = nd;
          queue.emplace(nd, k, next);
        }
      }
    }
    std::vector<Piece> rooms(cores.size());
    Piece unreached;
    for (int c = 0; c < n; ++c) {
      if (!free_space_.is_free(c)) continue;
      (label[c] >= 0 ? rooms[label[c]] : unreached).push_back(c);
    }
    std::vector<Piece> out;
    for (Piece& r : rooms) {
      if (!r.empty()) out.push_back(std::move(r));
    }
    if (!unreached.empty()) out.push_back(std::move(unreached));
    return out;
  }

  const Lattice& lattice_;
  const FreeSpace& free_space_;
  std::vector<double> clearance_;
  std::vector<int> mark_;
  int stamp_ = 0;
  double share_;
};

std::vector<int> table_of(const Lattice& lattice, const std::vector<Piece>& pieces) {
  std::vector<int> table(lattice.num_cells(), -1);
  for (int m = 0; m < static_cast<int>(pieces.size()); ++m) {
    for (const int c : pieces[m]) table[c] = m;
  }
  return table;
}

// The macro-states that violate C1 or C3, ascending; empty when the partition holds them. `not_convex` gets
// those that violate C1.
std::vector<int> violations(const Lattice& lattice, const FreeSpace& free_space,
                            const std::vector<Piece>& pieces, std::vector<int>* not_convex = nullptr) {
  const LevelReport report = check_macro_level(lattice, free_space, MacroStates(table_of(lattice, pieces)));
  std::vector<int> offending;
  for (const ConstraintCheck* check : {&report.c1, &report.c3}) {
    offending.insert(offending.end(), check->offending_states.begin(), check->offending_states.end());
  }
  std::sort(offending.begin(), offending.end());
  offending.erase(std::unique(offending.begin(), offending.end()), offending.end());
  if (not_convex != nullptr) *not_convex = report.c1.offending_states;
  return offending;
}

// Cuts every violating piece until C1 and C3 hold, keeping the partition with the fewest violations.
void repair(const Lattice& lattice, const FreeSpace& free_space, Segmenter& segmenter, std::size_t max_pieces,
            std::vector<Piece>& pieces) {
  std::vector<Piece> best = pieces;
  std::size_t best_count = std::numeric_limits<std::size_t>::max();
  for (int round = 0; round < max_repair_rounds; ++round) {
    std::vector<int> not_convex;
    const std::vector<int> offending = violations(lattice, free_space, pieces, &not_convex);
    if (offending.empty()) return;
    if (offending.size() < best_count) {
      best_count = offending.size();
      best = pieces;
    }
    if (pieces.size() > max_pieces) break;
    std::vector<Piece> next;
    for (int m = 0; m < static_cast<int>(pieces.size()); ++m) {
      if (!std::binary_search(offending.begin(), offending.end(), m)) {
        next.push_back(std::move(pieces[m]));
        continue;
      }
      const bool convexity = std::binary_search(not_convex.begin(), not_convex.end(), m);
      for (Piece& part :
           segmenter.cut(pieces[m], convexity ? Segmenter::Aim::convexity : Segmenter::Aim::halve))
        next.push_back(std::move(part));
    }
    // `next` holds every piece now (those of `pieces` were moved into it), cut or not.
    const bool stuck = next.size() == pieces.size();  // nothing could be cut further
    pieces = std::move(next);
    if (stuck) break;
  }
  if (violations(lattice, free_space, pieces).size() >= best_count) pieces = std::move(best);
}

// True when no free cell of another piece lies inside the convex hull of `piece` (C1 for one piece).
bool convex_among(const Lattice& lattice, const std::vector<int>& table, const Piece& piece, int self) {
  std::vector<Vec2> centres;
  centres.reserve(piece.size());
  for (const int c : piece) centres.push_back(lattice.centre(c));
  const Polygon hull = scenario::convex_hull(std::move(centres));
  if (hull.vertices.size() < 3) return true;
  const CellBox box = bounding_box(lattice, piece);
  const double margin = convexity_margin * lattice.step_length();
  for (int row = std::max(0, box.row_min - 1); row <= std::min(lattice.rows() - 1, box.row_max + 1); ++row) {
    for (int col = std::max(0, box.col_min - 1); col <= std::min(lattice.cols() - 1, box.col_max + 1);
         ++col) {
      const int cell = lattice.index(col, row);
      const int m = table[cell];
      if (m < 0 || m == self) continue;
      if (std::binary_search(piece.begin(), piece.end(), cell)) continue;
      if (scenario::strictly_inside_convex(hull, lattice.centre(cell), margin)) return false;
    }
  }
  return true;
}

// Merges each piece under a fifth of a share into the neighbour it shares the most moves with, when the union
// is convex (C1), fills its hull well and has no more neighbours than actions; C3 is checked by the repair.
void merge_slivers(const Lattice& lattice, const FreeSpace& free_space, Segmenter& segmenter,
                   std::vector<Piece>& pieces) {
  std::vector<int> table = table_of(lattice, pieces);
  std::vector<char> gone(pieces.size(), 0);
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (gone[i] || static_cast<double>(pieces[i].size()) >= sliver_share * segmenter.share()) continue;
    std::vector<std::pair<int, int>> shared;  // (moves, neighbour)
    for (const int c : pieces[i]) {
      for (int a = 0; a < free_space.num_actions(); ++a) {
        const int next = free_space.move_target(c, a);
        if (next < 0 || table[next] == static_cast<int>(i)) continue;
        auto it = std::find_if(shared.begin(), shared.end(),
                               [&](const auto& p) { return p.second == table[next]; });
        if (it == shared.end()) {
          shared.emplace_back(1, table[next]);
        } else {
          ++it->first;
        }
      }
    }
    std::sort(shared.begin(), shared.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    for (const auto& [moves, j] : shared) {
      Piece joined = pieces[i];
      joined.insert(joined.end(), pieces[j].begin(), pieces[j].end());
      std::sort(joined.begin(), joined.end());
      if (segmenter.solidity(joined) < min_solidity) continue;
      if (!convex_among(lattice, table, joined, j)) continue;
      // The union's neighbours.
      std::vector<int> neighbours;
      for (const int c : joined) {
        for (int a = 0; a < free_space.num_actions(); ++a) {
          const int next = free_space.move_target(c, a);
          if (next < 0) continue;
          const int m = table[next];
          if (m == j || m == static_cast<int>(i)) continue;
          if (std::find(neighbours.begin(), neighbours.end(), m) == neighbours.end()) neighbours.push_back(m);
        }
      }
      if (static_cast<int>(neighbours.size()) > free_space.num_actions()) continue;
      for (const int c : pieces[i]) table[c] = j;
      pieces[j] = std::move(joined);
      pieces[i].clear();
      gone[i] = 1;
      break;
    }
  }
  pieces.erase(std::remove_if(pieces.begin(), pieces.end(), [](const Piece& p) { return p.empty(); }),
               pieces.end());
}

// The goal's piece cut along the lines of the goal's bounding box (both ways, or columns or rows only), so
// that from each part one direction leads to the goal.
std::vector<Piece> split_at_goal(const Lattice& lattice, Segmenter& segmenter,
                                 const std::vector<Piece>& pieces, const std::vector<int>& goal_cells,
                                 bool by_cols, bool by_rows) {
  int c0 = lattice.cols(), c1 = -1, r0 = lattice.rows(), r1 = -1;
  for (const int g : goal_cells) {
    c0 = std::min(c0, lattice.col_of(g));
    c1 = std::max(c1, lattice.col_of(g));
    r0 = std::min(r0, lattice.row_of(g));
    r1 = std::max(r1, lattice.row_of(g));
  }
  std::vector<Piece> out;
  for (const Piece& piece : pieces) {
    const bool holds_goal = std::any_of(piece.begin(), piece.end(), [&](int c) {
      return std::binary_search(goal_cells.begin(), goal_cells.end(), c);
    });
    if (!holds_goal) {
      out.push_back(piece);
      continue;
    }
    std::array<Piece, 9> parts;
    for (const int c : piece) {
      const int col = lattice.col_of(c);
      const int row = lattice.row_of(c);
      const int x = by_cols ? (col < c0 ? 0 : col > c1 ? 2 : 1) : 1;
      const int y = by_rows ? (row < r0 ? 0 : row > r1 ? 2 : 1) : 1;
      parts[y * 3 + x].push_back(c);
    }
    for (const Piece& part : parts) {
      for (Piece& component : segmenter.components(part)) out.push_back(std::move(component));
    }
  }
  return out;
}

// Macro-states numbered by their lowest cell, so the numbering does not depend on the order of the cuts.
void number_in_reading_order(std::vector<Piece>& pieces) {
  std::sort(pieces.begin(), pieces.end(),
            [](const Piece& a, const Piece& b) { return a.front() < b.front(); });
}

}  // namespace

std::vector<double> clearance(const Lattice& lattice, const FreeSpace& free_space) {
  const int n = lattice.num_cells();
  std::vector<double> d(n, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  const double half = 0.5 * lattice.step_length();
  for (int c = 0; c < n; ++c) {
    if (!free_space.is_free(c)) {
      d[c] = 0.0;
      queue.emplace(0.0, c);
      continue;
    }
    // The lattice's border is a wall half a cell beyond a border cell's centre.
    for (int a = 0; a < lattice.num_actions(); ++a) {
      if (lattice.neighbour(c, a) < 0) {
        d[c] = std::min(d[c], half);
      }
    }
    if (d[c] < std::numeric_limits<double>::infinity()) queue.emplace(d[c], c);
  }
  while (!queue.empty()) {
    const auto [dist, cell] = queue.top();
    queue.pop();
    if (dist > d[cell]) continue;
    for (int a = 0; a < lattice.num_actions(); ++a) {
      const int next = lattice.neighbour(cell, a);
      if (next < 0) continue;
      // From a wall cell's centre half a step is inside the wall: a free cell beside a wall is half a step
      // clear of it.
      const double step = (lattice.centre(next) - lattice.centre(cell)).norm();
      const double nd = dist + (d[cell] == 0.0 ? step - half : step);
      if (nd < d[next]) {
        d[next] = nd;
        queue.emplace(nd, next);
      }
    }
  }
  for (int c = 0; c < n; ++c) {
    if (!free_space.is_free(c)) d[c] = 0.0;
  }
  return d;
}

std::vector<int> distance_partition(const Lattice& lattice, const FreeSpace& free_space, int target,
                                    const std::vector<int>& goal_cells) {
  if (target < 1) throw PartitionError("auto.target must be at least 1");
  if (target > free_space.free_count()) {
    throw PartitionError("auto.target " + std::to_string(target) + " exceeds the " +
                         std::to_string(free_space.free_count()) + " free cells");
  }
  Segmenter segmenter(lattice, free_space, target);
  const std::vector<Piece> rooms = segmenter.rooms();
  const std::size_t max_pieces =
      static_cast<std::size_t>(max_growth * std::max<double>(target, rooms.size())) + 8;
  const auto finish = [&](std::vector<Piece> pieces) {
    pieces = segmenter.cut_to(segmenter.cut_all(pieces), target);
    merge_slivers(lattice, free_space, segmenter, pieces);
    repair(lattice, free_space, segmenter, max_pieces, pieces);
    // The repair's cuts leave small pieces: merged back where C1-C3 allow, then repaired once more.
    merge_slivers(lattice, free_space, segmenter, pieces);
    repair(lattice, free_space, segmenter, max_pieces, pieces);
    return pieces;
  };
  const std::vector<Piece> cut_rooms = segmenter.cut_all(rooms);
  std::vector<Piece> pieces = finish(cut_rooms);
  if (!goal_cells.empty()) {
    std::vector<int> goal = goal_cells;
    std::sort(goal.begin(), goal.end());
    const bool holds = violations(lattice, free_space, pieces).empty();
    for (const auto& [by_cols, by_rows] :
         {std::pair{true, true}, std::pair{true, false}, std::pair{false, true}}) {
      std::vector<Piece> split = finish(split_at_goal(lattice, segmenter, cut_rooms, goal, by_cols, by_rows));
      if (violations(lattice, free_space, split).empty() || !holds) {
        pieces = std::move(split);
        break;
      }
    }
  }
  number_in_reading_order(pieces);
  return table_of(lattice, pieces);
}

}  // namespace cfq::discretisation
