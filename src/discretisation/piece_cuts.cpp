#include "cfq/discretisation/piece_cuts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

#include "cfq/scenario/geometry.hpp"

namespace cfq::discretisation {

namespace {

// A piece is cut while it is this many times longer than wide and holds a quarter of a share or more (a
// corridor into segments); a piece that is not convex among its neighbours (C1) is cut by the repair.
constexpr double max_elongation = 3.0;
constexpr double elongated_share = 0.25;
// A piece has axes of its own (cuts along them are tried) when it is this much longer than wide.
constexpr double clear_axis = 1.3;
// Each side of a cut keeps at least this fraction of the piece.
constexpr double min_side = 0.1;
// A cut's score: the moves that cross it, over the most that cross any cut of the piece, plus this weight
// times the imbalance of the two sides.
constexpr double imbalance_weight = 0.6;
// A cut for convexity is scored by the hull area its sides leave, plus these weights times its crossing and
// its imbalance.
constexpr double convexity_crossing_weight = 0.3;
constexpr double convexity_imbalance_weight = 0.2;
// Cut positions tried per orientation (quantiles of the cells' projections).
constexpr int cut_positions = 48;

}  // namespace

PieceCutter::PieceCutter(const Lattice& lattice, const FreeSpace& free_space, double share)
    : lattice_(lattice),
      free_space_(free_space),
      components_(free_space),
      mark_(lattice.num_cells(), 0),
      share_(share) {}

std::vector<Piece> PieceCutter::cut_all(const std::vector<Piece>& pieces) {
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

std::vector<Piece> PieceCutter::cut_to(std::vector<Piece> pieces, int target) {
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

std::vector<Piece> PieceCutter::cut(const Piece& piece, Aim aim) {
  const std::optional<std::vector<Piece>> sides = best_cut(piece, aim);
  if (!sides) return {piece};
  std::vector<Piece> parts;
  for (const Piece& side : *sides) {
    for (Piece& component : components_.of(side)) parts.push_back(std::move(component));
  }
  return parts;
}

double PieceCutter::solidity(const Piece& piece) const {
  return std::min(1.0, static_cast<double>(piece.size()) * lattice_.cell_area() / hull_area(piece));
}

double PieceCutter::hull_area(const Piece& piece) const {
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

bool PieceCutter::needs_cut(const Piece& piece) const {
  const double size = static_cast<double>(piece.size());
  if (size < 8.0) return false;
  return size >= elongated_share * share_ && elongation(piece) > max_elongation;
}

PieceCutter::Moments PieceCutter::moments(const Piece& piece) const {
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

double PieceCutter::elongation(const Piece& piece) const {
  const Moments m = moments(piece);
  const double t = 0.5 * (m.xx + m.yy);
  const double r = std::sqrt(0.25 * (m.xx - m.yy) * (m.xx - m.yy) + m.xy * m.xy);
  const double small = std::max(t - r, 1e-12);
  return std::sqrt((t + r) / small);
}

double PieceCutter::principal_angle(const Piece& piece) const {
  const Moments m = moments(piece);
  return 0.5 * std::atan2(2.0 * m.xy, m.xx - m.yy);
}

std::optional<std::vector<Piece>> PieceCutter::best_cut(const Piece& piece, Aim aim) {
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
    double score = (most_crossing > 0.0 ? c.crossing / most_crossing : 0.0) + imbalance_weight * c.imbalance;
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

}  // namespace cfq::discretisation
