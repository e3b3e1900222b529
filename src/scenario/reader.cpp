#include "cfq/scenario/reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace cfq::scenario {

namespace {

std::string kind_name(const Node& node) {
  switch (node.kind) {
    case Node::Kind::null:
      return "nothing";
    case Node::Kind::scalar:
      return "'" + node.scalar + "'";
    case Node::Kind::sequence:
      return "a list";
    case Node::Kind::map:
      return "a map";
  }
  return "?";
}

std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

}  // namespace

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above = min_open ? v > min : v >= min;
  const bool below = max_open ? v < max : v <= max;
  return above && below;
}

std::string Range::describe() const {
  const bool has_min = min > -1e307;
  const bool has_max = max < 1e307;
  if (has_min && !has_max) return min_open ? "> " + format_number(min) : ">= " + format_number(min);
  if (!has_min && has_max) return max_open ? "< " + format_number(max) : "<= " + format_number(max);
  return std::string(min_open ? "in (" : "in [") + format_number(min) + ", " + format_number(max) +
         (max_open ? ")" : "]");
}

void fail(const Node& node, const std::string& path, const std::string& message) {
  throw ScenarioError(node.where, path, message);
}

double as_number(const Node& node, const std::string& path, Range range) {
  if (!node.is_scalar()) fail(node, path, "expected a number, got " + kind_name(node));
  const std::string& text = node.scalar;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) {
    fail(node, path, "expected a number, got " + kind_name(node));
  }
  if (!range.contains(value)) fail(node, path, "must be " + range.describe() + ", got " + text);
  return value;
}

long long as_integer(const Node& node, const std::string& path, Range range) {
  if (!node.is_scalar()) fail(node, path, "expected an integer, got " + kind_name(node));
  const std::string& text = node.scalar;
  long long value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) {
    fail(node, path, "expected an integer, got " + kind_name(node));
  }
  if (!range.contains(static_cast<double>(value)))
    fail(node, path, "must be " + range.describe() + ", got " + text);
  return value;
}

bool as_bool(const Node& node, const std::string& path) {
  if (node.is_scalar()) {
    if (node.scalar == "true" || node.scalar == "yes" || node.scalar == "on") return true;
    if (node.scalar == "false" || node.scalar == "no" || node.scalar == "off") return false;
  }
  fail(node, path, "expected true or false, got " + kind_name(node));
}

std::string as_string(const Node& node, const std::string& path) {
  if (!node.is_scalar()) fail(node, path, "expected a string, got " + kind_name(node));
  return node.scalar;
}

std::vector<double> as_numbers(const Node& node, const std::string& path, std::size_t count, Range range) {
  if (!node.is_sequence() || node.items.size() != count) {
    fail(node, path, "expected a list of " + std::to_string(count) + " numbers, got " + kind_name(node));
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < count; ++i) {
    values.push_back(as_number(node.items[i], path + "[" + std::to_string(i) + "]", range));
  }
  return values;
}

Vec2 as_point(const Node& node, const std::string& path) {
  const std::vector<double> v = as_numbers(node, path, 2, coordinate);
  return {v[0], v[1]};
}

Rect as_rect(const Node& node, const std::string& path) {
  const std::vector<double> v = as_numbers(node, path, 4, coordinate);
  const Rect rect{v[0], v[1], v[2], v[3]};
  if (!(rect.xmax > rect.xmin) || !(rect.ymax > rect.ymin)) {
    fail(node, path, "expected [xmin, ymin, xmax, ymax] with xmax > xmin and ymax > ymin");
  }
  return rect;
}

std::size_t as_choice(const Node& node, const std::string& path,
                      const std::vector<std::string_view>& choices) {
  std::string options;
  for (std::string_view c : choices) options += (options.empty() ? "" : " | ") + std::string(c);
  if (!node.is_scalar()) fail(node, path, "expected one of " + options + ", got " + kind_name(node));
  const auto it = std::find(choices.begin(), choices.end(), node.scalar);
  if (it == choices.end()) fail(node, path, "expected one of " + options + ", got " + kind_name(node));
  return static_cast<std::size_t>(it - choices.begin());
}

std::string nearest(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& candidate : candidates) {
    const std::size_t d = edit_distance(word, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  return best;
}

namespace {
thread_local KeyRecorder* current_recorder = nullptr;
}  // namespace

KeyRecorder::KeyRecorder() : outer_(current_recorder) {
  current_recorder = this;
}

KeyRecorder::~KeyRecorder() {
  current_recorder = outer_;
}

void KeyRecorder::record(const std::string& path) {
  if (current_recorder == nullptr) return;
  std::string normal;
  bool in_index = false;
  for (const char c : path) {
    if (c == '[') {
      normal += "[]";
      in_index = true;
    } else if (c == ']') {
      in_index = false;
    } else if (!in_index) {
      normal += c;
    }
  }
  current_recorder->keys_.insert(std::move(normal));
}

MapReader::MapReader(const Node& node, std::string path) : node_(node), path_(std::move(path)) {
  if (!node.is_map() && !node.is_null()) fail(node, path_, "expected a map, got " + kind_name(node));
}

std::string MapReader::child_path(std::string_view key) const {
  return join(path_, key);
}

const Node* MapReader::optional(std::string_view key) {
  known_.emplace_back(key);
  KeyRecorder::record(child_path(key));
  const Node* child = node_.find(key);
  return child == nullptr || child->is_null() ? nullptr : child;
}

const Node& MapReader::required(std::string_view key) {
  const Node* child = optional(key);
  if (child == nullptr) fail(node_, child_path(key), "required key is missing");
  return *child;
}

double MapReader::number(std::string_view key, double fallback, Range range) {
  const Node* child = optional(key);
  return child == nullptr ? fallback : as_number(*child, child_path(key), range);
}

long long MapReader::integer(std::string_view key, long long fallback, Range range) {
  const Node* child = optional(key);
  return child == nullptr ? fallback : as_integer(*child, child_path(key), range);
}

bool MapReader::boolean(std::string_view key, bool fallback) {
  const Node* child = optional(key);
  return child == nullptr ? fallback : as_bool(*child, child_path(key));
}

std::string MapReader::string(std::string_view key, std::string fallback) {
  const Node* child = optional(key);
  return child == nullptr ? fallback : as_string(*child, child_path(key));
}

std::size_t MapReader::choice(std::string_view key, std::size_t fallback,
                              const std::vector<std::string_view>& choices) {
  const Node* child = optional(key);
  return child == nullptr ? fallback : as_choice(*child, child_path(key), choices);
}

void MapReader::finish() const {
  for (const Node::Entry& entry : node_.entries) {
    if (std::find(known_.begin(), known_.end(), entry.key) != known_.end()) continue;
    const std::string suggestion = nearest(entry.key, known_);
    throw ScenarioError(
        entry.key_where, join(path_, entry.key),
        "unknown key" + (suggestion.empty() ? std::string() : "; did you mean '" + suggestion + "'?"));
  }
}

// A scenario's and a variant's name name output files and JSON fields: valid UTF-8, no control characters,
// and short enough for a file name with its suffixes.
void check_name(const Node& node, const std::string& path, const std::string& name) {
  constexpr std::size_t max_name_bytes = 128;
  if (name.empty()) fail(node, path, "must not be empty");
  if (name.size() > max_name_bytes)
    fail(node, path,
         "has " + std::to_string(name.size()) + " bytes, above the limit of " +
             std::to_string(max_name_bytes));
  for (std::size_t i = 0; i < name.size();) {
    const auto byte = static_cast<unsigned char>(name[i]);
    if (byte < 0x20 || byte == 0x7f) fail(node, path, "must not contain control characters");
    const std::size_t length = byte < 0x80            ? 1
                               : (byte >> 5U) == 0x6  ? 2
                               : (byte >> 4U) == 0xe  ? 3
                               : (byte >> 3U) == 0x1e ? 4
                                                      : 0;
    bool valid = length > 0 && i + length <= name.size();
    for (std::size_t k = 1; valid && k < length; ++k)
      valid = (static_cast<unsigned char>(name[i + k]) >> 6U) == 0x2;
    if (!valid) fail(node, path, "is not valid UTF-8 (byte " + std::to_string(i) + ")");
    i += length;
  }
}

}  // namespace cfq::scenario
