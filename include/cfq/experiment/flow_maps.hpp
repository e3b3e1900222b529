// The flow as maps for the figures (the paper's Figures 5 and 6): mean_a N_TF per cell and the R_TF mask.
#pragma once

#include <filesystem>

#include "cfq/learning/compulsory_flow.hpp"
#include "cfq/world/layout.hpp"

namespace cfq::experiment {

// Writes (atomically) in `dir`: flow.txt (the table, loadable with learning.flow.source: file), n_tf_mean.csv
// and r_tf.csv: one line per lattice row from the TOP row down, one value per column (walls: empty in
// n_tf_mean.csv, -1 in r_tf.csv; else 1 inside R_TF, 0 outside).
void write_flow_maps(const learning::CompulsoryFlow& flow, const world::Layout& layout,
                     const std::filesystem::path& dir);

}  // namespace cfq::experiment
