#include "cfq/discretisation/segmentation_score.hpp"

#include <algorithm>
#include <map>

namespace cfq::discretisation {

RoomRaster rooms_of(const std::vector<std::uint8_t>& white, int width, int height,
                    const scenario::Vec2& origin, double resolution, int min_pixels) {
  RoomRaster raster;
  raster.origin = origin;
  raster.resolution = resolution;
  raster.width = width;
  raster.height = height;
  raster.room.assign(static_cast<std::size_t>(width) * height, -1);
  std::vector<char> seen(raster.room.size(), 0);
  std::vector<int> stack;
  std::vector<int> region;
  for (int start = 0; start < width * height; ++start) {
    if (white[start] == 0 || seen[start]) continue;
    region.clear();
    seen[start] = 1;
    stack.assign(1, start);
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      region.push_back(p);
      const int x = p % width;
      const int y = p / width;
      const int next[4][2] = {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}};
      for (const auto& [nx, ny] : next) {
        if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
        const int q = ny * width + nx;
        if (white[q] == 0 || seen[q]) continue;
        seen[q] = 1;
        stack.push_back(q);
      }
    }
    if (static_cast<int>(region.size()) < min_pixels) continue;
    for (const int p : region) raster.room[p] = raster.rooms;
    ++raster.rooms;
  }
  return raster;
}

SegmentationScore score_segmentation(const Lattice& lattice, const MacroStates& macro_states,
                                     const RoomRaster& truth) {
  // overlap[room][m]: pixels of the room on cells of macro-state m.
  std::vector<std::map<int, long long>> overlap(truth.rooms);
  std::map<int, long long> in_rooms;  // per macro-state, its pixels inside any room
  std::vector<long long> room_pixels(truth.rooms, 0);
  for (int y = 0; y < truth.height; ++y) {
    for (int x = 0; x < truth.width; ++x) {
      const int room = truth.room[static_cast<std::size_t>(y) * truth.width + x];
      if (room < 0) continue;
      const scenario::Vec2 p = truth.origin + truth.resolution * scenario::Vec2(x + 0.5, y + 0.5);
      const int cell = lattice.cell_of(p);
      const int m = cell < 0 ? -1 : macro_states.of(cell);
      if (m < 0) continue;
      ++overlap[room][m];
      ++in_rooms[m];
      ++room_pixels[room];
    }
  }
  SegmentationScore score;
  const double pixel_area = truth.resolution * truth.resolution;
  std::map<int, long long> best_room_overlap;  // per macro-state, its overlap with its best room
  int rooms_scored = 0;
  for (int room = 0; room < truth.rooms; ++room) {
    RoomMatch match;
    match.room = room;
    match.area = static_cast<double>(room_pixels[room]) * pixel_area;
    long long best = 0;
    for (const auto& [m, n] : overlap[room]) {
      if (n > best) {
        best = n;
        match.best_macro_state = m;
      }
      best_room_overlap[m] = std::max(best_room_overlap[m], n);
    }
    if (room_pixels[room] > 0) {
      match.recall = static_cast<double>(best) / static_cast<double>(room_pixels[room]);
      score.mean_recall += match.recall;
      ++rooms_scored;
    }
    score.rooms.push_back(match);
  }
  if (rooms_scored > 0) score.mean_recall /= rooms_scored;
  for (const auto& [m, n] : in_rooms) {
    score.mean_precision += static_cast<double>(best_room_overlap[m]) / static_cast<double>(n);
    ++score.macro_states_scored;
  }
  if (score.macro_states_scored > 0) score.mean_precision /= score.macro_states_scored;
  return score;
}

}  // namespace cfq::discretisation
