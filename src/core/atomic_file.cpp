#include "cfq/core/atomic_file.hpp"

#include <fcntl.h>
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

std::filesystem::path temporary_beside(const std::filesystem::path& target) {
  std::filesystem::path temporary = target;
  temporary += ".tmp." + std::to_string(::getpid());
  return temporary;
}

int open_for_writing(const std::filesystem::path& temporary, const std::filesystem::path& target) {
  std::error_code ec;
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path(), ec);
  if (ec) throw io_error("create the folder of", target, ec.value());
  const int descriptor = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (descriptor < 0) throw io_error("write", target, errno);
  return descriptor;
}

}  // namespace

DescriptorBuffer::DescriptorBuffer(int descriptor) : descriptor_(descriptor) {
  setp(buffer_.data(), buffer_.data() + buffer_.size());
}

bool DescriptorBuffer::write_all(const char* data, std::size_t count) {
  if (error_ != 0) return false;
  while (count > 0) {
    const ssize_t written = ::write(descriptor_, data, count);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) {
      error_ = written < 0 ? errno : EIO;
      return false;
    }
    data += written;
    count -= static_cast<std::size_t>(written);
  }
  return true;
}

bool DescriptorBuffer::drain() {
  const bool ok = write_all(pbase(), static_cast<std::size_t>(pptr() - pbase()));
  setp(buffer_.data(), buffer_.data() + buffer_.size());
  return ok;
}

DescriptorBuffer::int_type DescriptorBuffer::overflow(int_type c) {
  if (!drain()) return traits_type::eof();
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  *pptr() = traits_type::to_char_type(c);
  pbump(1);
  return c;
}

std::streamsize DescriptorBuffer::xsputn(const char* data, std::streamsize count) {
  if (count <= epptr() - pptr()) {
    traits_type::copy(pptr(), data, static_cast<std::size_t>(count));
    pbump(static_cast<int>(count));
    return count;
  }
  if (!drain() || !write_all(data, static_cast<std::size_t>(count))) return 0;
  return count;
}

int DescriptorBuffer::sync() {
  return drain() ? 0 : -1;
}

AtomicFile::AtomicFile(std::filesystem::path target)
    : target_(file_to_replace(target)),
      temporary_(temporary_beside(target_)),
      descriptor_(open_for_writing(temporary_, target_)),
      buffer_(descriptor_),
      out_(&buffer_) {}

void AtomicFile::close_descriptor() {
  if (descriptor_ < 0) return;
  const int descriptor = descriptor_;
  descriptor_ = -1;
  if (::close(descriptor) != 0) throw io_error("write", target_, errno);
}

AtomicFile::~AtomicFile() {
  if (descriptor_ >= 0) ::close(descriptor_);
  if (committed_) return;
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);
}

void AtomicFile::commit() {
  out_.flush();
  if (buffer_.error() != 0 || !out_) throw io_error("write", target_, buffer_.error());
  close_descriptor();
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
