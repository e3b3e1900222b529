#include "cfq/scenario/error.hpp"

#include <utility>

namespace cfq::scenario {

namespace {

std::string format(const Location& where, const std::string& key_path, const std::string& message) {
  std::string line =
      where.file + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) + ": ";
  if (!key_path.empty()) line += key_path + ": ";
  return escape_for_line(line + message);
}

}  // namespace

std::string escape_for_line(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (byte < 0x20 || byte == 0x7f) {
      static constexpr char digits[] = "0123456789abcdef";
      out += "\\x";
      out += digits[byte >> 4U];
      out += digits[byte & 0xfU];
    } else {
      out += c;
    }
  }
  return out;
}

ScenarioError::ScenarioError(Location where, std::string key_path, std::string message)
    : std::runtime_error(format(where, key_path, message)),
      where_(std::move(where)),
      key_path_(std::move(key_path)),
      message_(std::move(message)) {}

}  // namespace cfq::scenario
