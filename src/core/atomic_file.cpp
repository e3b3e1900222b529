#include "cfq/core/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <string>

#include "cfq/core/io_error.hpp"

namespace cfq::core {

namespace {

// The file to replace: the target itself, or the regular file a symlink points to (written through, so the
// link stays a link). Anything else that exists there (a device, a directory, a FIFO) is refused: renaming
// over it would replace it.
std::filesystem::path file_to_replace(const std::filesystem::path& target) {
  std::error_code ec;
  const auto status = std::filesystem::symlink_status(target, ec);
  if (ec || !std::filesystem::exists(status)) return target;
  std::filesystem::path resolved = target;
  if (std::filesystem::is_symlink(status)) {
    resolved = std::filesystem::weakly_canonical(target, ec);
    if (ec) throw IoError("cannot write '" + target.string() + "': cannot resolve the symbolic link");
    if (!std::filesystem::exists(resolved, ec)) return resolved;
  }
  if (!std::filesystem::is_regular_file(resolved, ec)) {
    throw IoError("cannot write '" + target.string() + "': it exists and is not a regular file");
  }
  return resolved;
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target) : target_(file_to_replace(target)) {
  std::error_code ec;
  if (target_.has_parent_path()) std::filesystem::create_directories(target_.parent_path(), ec);
  if (ec) throw io_error("create the folder of", target_, ec.value());
  temporary_ = target_;
  temporary_ += ".tmp." + std::to_string(::getpid());
  errno = 0;
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) throw io_error("write", target_, errno);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);
}

void AtomicFile::commit() {
  errno = 0;
  out_.flush();
  if (!out_) throw io_error("write", target_, errno);
  out_.close();
  if (!out_) throw io_error("write", target_, errno);
  std::error_code ec;
  std::filesystem::rename(temporary_, target_, ec);
  if (ec) throw io_error("rename '" + temporary_.string() + "' to", target_, ec.value());
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& target, std::string_view content) {
  AtomicFile file(target);
  file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  file.commit();
}

}  // namespace cfq::core
