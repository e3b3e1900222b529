#include "cfq/discretisation/pieces.hpp"

#include <algorithm>

namespace cfq::discretisation {

PieceComponents::PieceComponents(const FreeSpace& free_space)
    : free_space_(free_space), mark_(free_space.num_cells(), 0) {}

std::vector<Piece> PieceComponents::of(const Piece& cells) {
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

}  // namespace cfq::discretisation
