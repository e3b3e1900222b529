#include "cfq/learning/q_table.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include "cfq/core/atomic_file.hpp"
#include "cfq/core/read_file.hpp"

namespace cfq::learning {

void save_table(const QTable& table, std::string_view kind, const std::filesystem::path& file) {
  core::AtomicFile out(file);
  std::ostream& stream = out.stream();
  stream << "cfq-table 1 " << kind << ' ' << table.rows() << ' ' << table.cols() << '\n';
  stream.precision(17);
  for (Eigen::Index r = 0; r < table.rows(); ++r) {
    for (Eigen::Index c = 0; c < table.cols(); ++c) stream << (c == 0 ? "" : " ") << table(r, c);
    stream << '\n';
  }
  out.commit();
}

QTable load_table(std::string_view kind, Eigen::Index rows, Eigen::Index cols,
                  const std::filesystem::path& file) {
  core::check_regular_file(file, 4096 + 32LL * rows * cols);  // 25 characters a value at most
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read table '" + file.string() + "'");
  std::string magic;
  int version = 0;
  std::string saved_kind;
  Eigen::Index saved_rows = 0;
  Eigen::Index saved_cols = 0;
  in >> magic >> version >> saved_kind >> saved_rows >> saved_cols;
  if (magic != "cfq-table" || version != 1 || saved_kind != kind) {
    throw std::runtime_error("'" + file.string() + "' is not a cfq " + std::string(kind) + " table");
  }
  if (saved_rows != rows || saved_cols != cols) {
    throw std::runtime_error("table '" + file.string() + "' is " + std::to_string(saved_rows) + " x " +
                             std::to_string(saved_cols) + ", the scenario needs " + std::to_string(rows) +
                             " x " + std::to_string(cols));
  }
  QTable table(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    for (Eigen::Index c = 0; c < cols; ++c) {
      if (!(in >> table(r, c)) || !std::isfinite(table(r, c))) {
        throw std::runtime_error("table '" + file.string() + "' is truncated or holds a bad value");
      }
    }
  }
  return table;
}

}  // namespace cfq::learning
