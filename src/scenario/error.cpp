#include "cfq/scenario/error.hpp"

#include <utility>

namespace cfq::scenario {

namespace {
std::string format(const Location& where, const std::string& key_path, const std::string& message) {
  std::string line =
      where.file + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) + ": ";
  if (!key_path.empty()) line += key_path + ": ";
  return line + message;
}
}  // namespace

ScenarioError::ScenarioError(Location where, std::string key_path, std::string message)
    : std::runtime_error(format(where, key_path, message)),
      where_(std::move(where)),
      key_path_(std::move(key_path)),
      message_(std::move(message)) {}

}  // namespace cfq::scenario
