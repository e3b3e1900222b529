// Files written atomically: the content goes to a temporary file beside the target, which is renamed over the
// target only when complete, so a reader (or a crash) never sees a half-written output.
#pragma once

#include <array>
#include <filesystem>
#include <ostream>
#include <streambuf>
#include <string_view>

namespace cfq::core {

// A stream buffer over a POSIX file descriptor that keeps the errno of its first failed write, so that a full
// disk is reported as ENOSPC when the file is committed, however long before the failure happened (a
// std::ofstream forgets why it went bad).
class DescriptorBuffer : public std::streambuf {
 public:
  explicit DescriptorBuffer(int descriptor);
  [[nodiscard]] int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* data, std::streamsize count) override;
  int sync() override;

 private:
  bool write_all(const char* data, std::size_t count);
  bool drain();
  int descriptor_;
  int error_ = 0;
  std::array<char, 1 << 16> buffer_{};
};

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  // removes the temporary file when commit() was not reached
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  [[nodiscard]] std::ostream& stream() { return out_; }
  // Flushes, closes and renames over the target. Throws IoError on any I/O failure, with the errno of the
  // first one (ENOSPC on a full disk).
  void commit();

 private:
  void close_descriptor();
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  int descriptor_ = -1;
  DescriptorBuffer buffer_;
  std::ostream out_;
  bool committed_ = false;
};

void write_file_atomically(const std::filesystem::path& target, std::string_view content);

}  // namespace cfq::core
