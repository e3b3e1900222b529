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

namespace {

// The length of a UTF-8 sequence at `at` that Unicode counts as a line break or control: a C1 control
// (U+0080-U+009F, among them U+0085 NEXT LINE) or U+2028/U+2029 (LINE and PARAGRAPH SEPARATOR). 0 for any
// other.
std::size_t unicode_break_at(const std::string& text, std::size_t at) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  if (byte(at) == 0xC2 && at + 1 < text.size() && byte(at + 1) >= 0x80 && byte(at + 1) <= 0x9F) return 2;
  if (byte(at) == 0xE2 && at + 2 < text.size() && byte(at + 1) == 0x80 &&
      (byte(at + 2) == 0xA8 || byte(at + 2) == 0xA9))
    return 3;
  return 0;
}

// The code point of a two- or three-byte UTF-8 sequence, as \uXXXX.
std::string escaped_code_point(const std::string& text, std::size_t at, std::size_t length) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned>(static_cast<unsigned char>(text[i])); };
  const unsigned code =
      length == 2 ? ((byte(at) & 0x1FU) << 6U) | (byte(at + 1) & 0x3FU)
                  : ((byte(at) & 0x0FU) << 12U) | ((byte(at + 1) & 0x3FU) << 6U) | (byte(at + 2) & 0x3FU);
  static constexpr char digits[] = "0123456789abcdef";
  std::string out = "\\u";
  for (int shift = 12; shift >= 0; shift -= 4) out += digits[(code >> static_cast<unsigned>(shift)) & 0xFU];
  return out;
}

}  // namespace

std::string escape_for_line(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const auto byte = static_cast<unsigned char>(c);
    if (const std::size_t length = unicode_break_at(text, i); length > 0) {
      out += escaped_code_point(text, i, length);
      i += length - 1;
    } else if (c == '\n') {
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
