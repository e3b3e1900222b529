// The distance method's second stage (room_segmentation): pieces of free space cut by straight lines, at
// the lattice's orientations or along a piece's own axes, while they are much longer than wide (a corridor
// into segments) and until there are as many as the target asks for; a line is cheap where few moves cross it
// (at a reflex corner, a narrowing) and where it leaves two parts of balanced size. The repair (stage 3) cuts
// a piece that is not convex among its neighbours (C1) at the line that leaves the least of its hulls.
#pragma once

#include <optional>
#include <vector>

#include "cfq/discretisation/free_space.hpp"
#include "cfq/discretisation/lattice.hpp"
#include "cfq/discretisation/pieces.hpp"

namespace cfq::discretisation {

class PieceCutter {
 public:
  // share: the free cells per macro-state the target asks for.
  PieceCutter(const Lattice& lattice, const FreeSpace& free_space, double share);

  [[nodiscard]] double share() const { return share_; }
  // Step 2a: each piece cut until it is convex enough and not too long.
  [[nodiscard]] std::vector<Piece> cut_all(const std::vector<Piece>& pieces);
  // Step 2b: the largest pieces halved until there are `target` (never fewer pieces than rooms: a doorway is
  // never merged away).
  [[nodiscard]] std::vector<Piece> cut_to(std::vector<Piece> pieces, int target);
  // What a cut is for: halving a piece (its size, its length, its neighbours) or making it convex.
  enum class Aim { halve, convexity };
  // A piece cut once at its best line (its parts each connected); the piece itself when no line fits.
  [[nodiscard]] std::vector<Piece> cut(const Piece& piece, Aim aim = Aim::halve);
  // The connected parts of a set of free cells.
  [[nodiscard]] std::vector<Piece> components(const Piece& cells) { return components_.of(cells); }
  // The share of its convex hull (grown by half a cell all round, Steiner's formula) that a piece's cells
  // fill: 1 for a rectangle or a rotated room, about 0.86 for an L of arms half as wide as long.
  [[nodiscard]] double solidity(const Piece& piece) const;
  // The area of a piece's convex hull grown by half a cell all round.
  [[nodiscard]] double hull_area(const Piece& piece) const;

 private:
  int next_stamp() { return ++stamp_; }
  // A piece large enough and much longer than wide (a corridor, to be cut into segments).
  [[nodiscard]] bool needs_cut(const Piece& piece) const;
  // The second moments of a piece's cell centres about their mean.
  struct Moments {
    double xx = 0.0, yy = 0.0, xy = 0.0;
  };
  [[nodiscard]] Moments moments(const Piece& piece) const;
  // The ratio of the principal axes of a piece's cells.
  [[nodiscard]] double elongation(const Piece& piece) const;
  [[nodiscard]] double principal_angle(const Piece& piece) const;
  // The two sides of the cheapest straight cut of a piece, over eight orientations and the piece's own axes.
  [[nodiscard]] std::optional<std::vector<Piece>> best_cut(const Piece& piece, Aim aim);

  const Lattice& lattice_;
  const FreeSpace& free_space_;
  PieceComponents components_;
  std::vector<int> mark_;  // a piece's cells, by stamp (best_cut)
  int stamp_ = 0;
  double share_;
};

}  // namespace cfq::discretisation
