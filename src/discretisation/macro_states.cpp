#include "cfq/discretisation/macro_states.hpp"

#include <algorithm>
#include <array>
#include <sstream>

#include "cfq/discretisation/auto_partition.hpp"
#include "cfq/discretisation/room_segmentation.hpp"

namespace cfq::discretisation {

namespace {

std::string describe_cell(const Lattice& lattice, int cell) {
  std::ostringstream out;
  const Vec2 c = lattice.centre(cell);
  out << "cell (" << lattice.col_of(cell) << ", " << lattice.row_of(cell) << ") at (" << c.x() << ", "
      << c.y() << ")";
  return out.str();
}

std::vector<int> uniform_table(const Lattice& lattice, int blocks_x, int blocks_y) {
  if (blocks_x <= 0 || blocks_y <= 0) throw PartitionError("uniform blocks must be positive");
  if (blocks_x > lattice.cols() || blocks_y > lattice.rows()) {
    throw PartitionError("uniform blocks exceed the lattice's " + std::to_string(lattice.cols()) + " x " +
                         std::to_string(lattice.rows()) + " cells");
  }
  // Block i spans the cells floor(i * n / k) <= c < floor((i + 1) * n / k): near-equal, exact when k divides
  // n.
  const auto block_of = [](int cells, int blocks) {
    std::vector<int> block(cells);
    for (int i = 0; i < blocks; ++i) {
      const auto begin = static_cast<int>(static_cast<long long>(i) * cells / blocks);
      const auto end = static_cast<int>(static_cast<long long>(i + 1) * cells / blocks);
      std::fill(block.begin() + begin, block.begin() + end, i);
    }
    return block;
  };
  const std::vector<int> column_block = block_of(lattice.cols(), blocks_x);
  const std::vector<int> row_block = block_of(lattice.rows(), blocks_y);
  std::vector<int> table(lattice.num_cells());
  for (int cell = 0; cell < lattice.num_cells(); ++cell) {
    table[cell] = row_block[lattice.row_of(cell)] * blocks_x + column_block[lattice.col_of(cell)];
  }
  return table;
}

std::vector<int> rect_table(const Lattice& lattice, const FreeSpace& free_space,
                            const std::vector<scenario::Rect>& rects) {
  std::vector<int> table(lattice.num_cells(), -1);
  for (int cell = 0; cell < lattice.num_cells(); ++cell) {
    const Vec2 c = lattice.centre(cell);
    for (int r = 0; r < static_cast<int>(rects.size()); ++r) {
      if (!rects[r].contains(c)) continue;
      if (table[cell] >= 0) {
        throw PartitionError(describe_cell(lattice, cell) + " is covered twice, by rects " +
                             std::to_string(table[cell]) + " and " + std::to_string(r));
      }
      table[cell] = r;
    }
    if (table[cell] < 0 && free_space.is_free(cell)) {
      throw PartitionError("free " + describe_cell(lattice, cell) + " is covered by no rect");
    }
  }
  for (int r = 0; r < static_cast<int>(rects.size()); ++r) {
    if (std::find(table.begin(), table.end(), r) == table.end()) {
      throw PartitionError("rect " + std::to_string(r) + " holds no cell centre");
    }
  }
  return table;
}

std::vector<int> label_table(const Lattice& lattice, const scenario::LabelImage& image) {
  if (image.width <= 0 || image.height <= 0) throw PartitionError("the label image is empty");
  const Rect& b = lattice.bounds();
  std::vector<int> levels(lattice.num_cells());
  std::array<bool, 256> used{};
  for (int cell = 0; cell < lattice.num_cells(); ++cell) {
    const Vec2 c = lattice.centre(cell);
    const int col =
        std::clamp(static_cast<int>((c.x() - b.xmin) / b.width() * image.width), 0, image.width - 1);
    // Image rows run top to bottom while y runs up.
    const int row =
        std::clamp(static_cast<int>((b.ymax - c.y()) / b.height() * image.height), 0, image.height - 1);
    levels[cell] = image.levels[static_cast<std::size_t>(row) * image.width + col];
    used[levels[cell]] = true;
  }
  std::array<int, 256> number{};
  int next = 0;
  for (int level = 0; level < 256; ++level) number[level] = used[level] ? next++ : -1;
  for (int& level : levels) level = number[level];
  return levels;
}

// A derived partition that leaves a free cell without a macro-state is refused here, before a learner
// indexes its tables with -1.
std::vector<int> covering(const FreeSpace& free_space, std::vector<int> table) {
  const std::vector<std::uint8_t>& free = free_space.mask();
  long long uncovered = 0;
  for (std::size_t c = 0; c < table.size() && c < free.size(); ++c) uncovered += free[c] && table[c] < 0;
  if (uncovered > 0) {
    throw PartitionError("the derived partition leaves " + std::to_string(uncovered) + " of " +
                         std::to_string(free_space.free_count()) +
                         " free cells without a macro-state (a defect of the method: try another "
                         "macro_states.auto.target or method)");
  }
  return table;
}

}  // namespace

MacroStates::MacroStates(std::vector<int> table) : table_(std::move(table)) {
  count_ = table_.empty() ? 0 : *std::max_element(table_.begin(), table_.end()) + 1;
}

MacroStates MacroStates::build(const Lattice& lattice, const FreeSpace& free_space,
                               const scenario::MacroStatesConfig& config,
                               const std::vector<int>& goal_cells) {
  switch (config.kind) {
    case scenario::MacroKind::uniform:
      return MacroStates(uniform_table(lattice, config.blocks_x, config.blocks_y));
    case scenario::MacroKind::rects:
      return MacroStates(rect_table(lattice, free_space, config.rects));
    case scenario::MacroKind::labels:
      return MacroStates(label_table(lattice, config.labels));
    case scenario::MacroKind::automatic: {
      // A target that follows the run's length is no more than the free cells; a given one is checked.
      const int target = config.auto_target_from_run
                             ? std::min(config.auto_target, std::max(1, free_space.free_count()))
                             : config.auto_target;
      const std::vector<int> goal = config.auto_split_goal ? goal_cells : std::vector<int>{};
      return MacroStates(covering(free_space, config.auto_method == scenario::AutoMethod::distance
                                                  ? distance_partition(lattice, free_space, target, goal)
                                                  : rooms_partition(lattice, free_space, target, goal)));
    }
  }
  throw PartitionError("unknown macro-state kind");
}

std::string target_note(const scenario::MacroStatesConfig& config, int count) {
  if (config.kind != scenario::MacroKind::automatic) return {};
  const double ratio = static_cast<double>(count) / config.auto_target;
  if (ratio <= 1.5 && ratio >= 1.0 / 1.5) return {};
  const std::string given = config.auto_target_from_run
                                ? std::to_string(config.auto_target) + " (auto, from experiment.episodes)"
                                : std::to_string(config.auto_target);
  return "macro_states.auto.target " + given + " gives " + std::to_string(count) + " macro-states: " +
         (ratio > 1.0
              ? "the floor's rooms and corridors are never merged across a doorway, and C1-C3 cut some "
                "further"
              : "the free space has no more structure to cut at, and smaller pieces would be slivers");
}

std::string partition_advice(const scenario::MacroStatesConfig& config, bool holds) {
  if (holds || config.kind != scenario::MacroKind::uniform) return {};
  return "uniform blocks cut this floor's rooms apart: macro_states: {auto: {}} derives the macro-states "
         "from the "
         "map so that C1-C3 hold (docs/maps.md)";
}

std::vector<std::vector<int>> MacroStates::cells_of_each() const {
  std::vector<std::vector<int>> cells(count_);
  for (int cell = 0; cell < static_cast<int>(table_.size()); ++cell) {
    if (table_[cell] >= 0) cells[table_[cell]].push_back(cell);
  }
  return cells;
}

}  // namespace cfq::discretisation
