// The one error type of scenario loading: it knows where in which file the problem is.
#pragma once

#include <stdexcept>
#include <string>

namespace cfq::scenario {

// A place in a scenario file; line and column are 1-based.
struct Location {
  std::string file;
  int line = 0;
  int column = 0;
};

// The text with line breaks, tabs and other control characters escaped (\n, \r, \t, \xNN), so that what an
// error echoes of the input stays on one line.
[[nodiscard]] std::string escape_for_line(const std::string& text);

// Formats as the one-line `FILE:LINE:COLUMN: KEY.PATH: what is wrong`, escaped by escape_for_line.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(Location where, std::string key_path, std::string message);

  [[nodiscard]] const Location& where() const { return where_; }
  [[nodiscard]] const std::string& key_path() const { return key_path_; }
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  Location where_;
  std::string key_path_;
  std::string message_;
};

}  // namespace cfq::scenario
