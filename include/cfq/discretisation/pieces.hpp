// Pieces of a lattice's free space as the distance method handles them (room_segmentation): a piece is a set
// of free cells, ascending, and its connected parts are those joined by moves that stay inside it.
#pragma once

#include <vector>

#include "cfq/discretisation/free_space.hpp"

namespace cfq::discretisation {

using Piece = std::vector<int>;  // free cells, ascending

// The connected parts of sets of free cells, with a scratch mark per cell reused from one call to the next.
class PieceComponents {
 public:
  explicit PieceComponents(const FreeSpace& free_space);

  // The connected parts of `cells` by moves that stay inside them, each ascending, in the order of their
  // first cell in `cells`.
  [[nodiscard]] std::vector<Piece> of(const Piece& cells);

 private:
  int next_stamp() { return ++stamp_; }

  const FreeSpace& free_space_;
  std::vector<int> mark_;
  int stamp_ = 0;
};

}  // namespace cfq::discretisation
