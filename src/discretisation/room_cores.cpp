#include "cfq/discretisation/room_cores.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <tuple>

namespace cfq::discretisation {

namespace {

// A room core is at least this large (m^2; the benchmark's specks are under a square metre) ...
constexpr double min_room_area = 1.0;
// ... and its clearance rises at least this far (m) above the level at which it parts from its neighbours:
// a doorway, not a dent in a wall or a chair.
constexpr double min_persistence = 0.15;
// The clearance levels are tried in steps of this fraction of a cell.
constexpr double level_step = 0.5;

// Room cores: the free space examined at rising clearance levels, a region kept whole until it parts into
// two or more regions that stand out.
std::vector<Piece> find_cores(const Lattice& lattice, const FreeSpace& free_space,
                              const std::vector<double>& clearance_of, PieceComponents& components) {
  const double cell_area = lattice.cell_area();
  const auto min_cells = static_cast<std::size_t>(std::max(4.0, std::ceil(min_room_area / cell_area)));
  const double step = level_step * lattice.step_length();
  std::vector<Piece> cores;
  Piece all;
  for (int c = 0; c < free_space.num_cells(); ++c) {
    if (free_space.is_free(c)) all.push_back(c);
  }
  struct Pending {
    Piece cells;
    double level;
  };
  std::vector<Pending> pending;
  for (Piece& part : components.of(all)) pending.push_back({std::move(part), 0.0});
  while (!pending.empty()) {
    Pending region = std::move(pending.back());
    pending.pop_back();
    for (double level = region.level + step;; level += step) {
      Piece above;
      for (const int c : region.cells) {
        if (clearance_of[c] > level) above.push_back(c);
      }
      std::vector<Piece> standing;
      for (Piece& part : components.of(above)) {
        double peak = 0.0;
        for (const int c : part) peak = std::max(peak, clearance_of[c]);
        if (part.size() >= min_cells && peak - level >= min_persistence) standing.push_back(std::move(part));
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
std::vector<Piece> grow(const Lattice& lattice, const FreeSpace& free_space,
                        const std::vector<Piece>& cores) {
  const int n = free_space.num_cells();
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
  std::vector<double> length(free_space.num_actions());
  const int middle = lattice.index(lattice.cols() / 2, lattice.rows() / 2);
  for (int a = 0; a < free_space.num_actions(); ++a) {
    const int next = lattice.neighbour(middle, a);
    length[a] = next < 0 ? lattice.step_length() : (lattice.centre(next) - lattice.centre(middle)).norm();
  }
  while (!queue.empty()) {
    const auto [d, k, cell] = queue.top();
    queue.pop();
    if (label[cell] >= 0) continue;
    label[cell] = k;
    for (int a = 0; a < free_space.num_actions(); ++a) {
      const int next = free_space.move_target(cell, a);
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
    if (!free_space.is_free(c)) continue;
    (label[c] >= 0 ? rooms[label[c]] : unreached).push_back(c);
  }
  std::vector<Piece> out;
  for (Piece& r : rooms) {
    if (!r.empty()) out.push_back(std::move(r));
  }
  if (!unreached.empty()) out.push_back(std::move(unreached));
  return out;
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

std::vector<Piece> find_rooms(const Lattice& lattice, const FreeSpace& free_space,
                              PieceComponents& components) {
  const std::vector<Piece> cores =
      find_cores(lattice, free_space, clearance(lattice, free_space), components);
  return grow(lattice, free_space, cores);
}

}  // namespace cfq::discretisation
