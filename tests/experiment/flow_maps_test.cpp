#include "cfq/experiment/flow_maps.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "cfq/learning/flow_learning.hpp"
#include "support/layouts.hpp"
#include "support/temp_dir.hpp"

using namespace cfq;

namespace {

std::vector<std::vector<std::string>> csv_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream fields_in(line);
    for (std::string f; std::getline(fields_in, f, ',');) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(fields);
  }
  return rows;
}

}  // namespace

TEST_CASE("flow maps: the top row first, walls marked, R_TF where the flow says, and a loadable table",
          "[experiment][flow]") {
  const auto layout = test::house_layout({"physics.backend=grid"});
  core::Random random(3);
  const learning::CompulsoryFlow flow = learning::make_flow(layout, random);
  test::TempDir dir;
  experiment::write_flow_maps(flow, *layout, dir.path());
  const auto& lattice = layout->lattice();
  const auto mean = csv_of(dir.path() / "n_tf_mean.csv");
  const auto rtf = csv_of(dir.path() / "r_tf.csv");
  REQUIRE(static_cast<int>(rtf.size()) == lattice.rows());
  REQUIRE(static_cast<int>(mean.size()) == lattice.rows());
  int inside = 0;
  for (int row = 0; row < lattice.rows(); ++row) {
    REQUIRE(static_cast<int>(rtf[row].size()) == lattice.cols());
    for (int col = 0; col < lattice.cols(); ++col) {
      const int cell = (lattice.rows() - 1 - row) * lattice.cols() + col;  // the file's first line is the top
      const bool free = layout->free_space().is_free(cell);
      CHECK(rtf[row][col] == (free ? (flow.in_rtf(cell) ? "1" : "0") : "-1"));
      CHECK(mean[row][col].empty() == !free);
      inside += rtf[row][col] == "1";
    }
  }
  CHECK(inside > 0);
  learning::CompulsoryFlow loaded(lattice, flow.n_min(), layout->scenario().learning.cfq.pi_tf);
  loaded.load_values(dir.path() / "flow.txt");
  CHECK(loaded.table() == flow.table());
}
