#include "cfq/experiment/flow_maps.hpp"

#include <sstream>

#include "cfq/core/atomic_file.hpp"

namespace cfq::experiment {

void write_flow_maps(const learning::CompulsoryFlow& flow, const world::Layout& layout,
                     const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  flow.save(dir / "flow.txt");
  const auto& lattice = layout.lattice();
  std::ostringstream mean;
  std::ostringstream region;
  mean.precision(9);
  for (int row = lattice.rows() - 1; row >= 0; --row) {
    for (int col = 0; col < lattice.cols(); ++col) {
      const int cell = lattice.index(col, row);
      const bool free = layout.free_space().is_free(cell);
      if (col > 0) {
        mean << ',';
        region << ',';
      }
      if (free) mean << flow.mean(cell);
      region << (free ? (flow.in_rtf(cell) ? 1 : 0) : -1);
    }
    mean << '\n';
    region << '\n';
  }
  core::write_file_atomically(dir / "n_tf_mean.csv", mean.str());
  core::write_file_atomically(dir / "r_tf.csv", region.str());
}

}  // namespace cfq::experiment
