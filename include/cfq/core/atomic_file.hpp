// Files written atomically: the content goes to a temporary file beside the target, which is renamed over the
// target only when complete, so a reader (or a crash) never sees a half-written output.
#pragma once

#include <filesystem>
#include <fstream>
#include <string_view>

namespace cfq::core {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  // removes the temporary file when commit() was not reached
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  [[nodiscard]] std::ofstream& stream() { return out_; }
  // Flushes, closes and renames over the target. Throws std::runtime_error on any I/O failure.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

void write_file_atomically(const std::filesystem::path& target, std::string_view content);

}  // namespace cfq::core
