#include "cfq/core/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <string>

#include "cfq/core/io_error.hpp"

namespace cfq::core {

namespace {

// The pid the holder wrote into the lock file; empty when it has not written it yet.
std::string holder_of(int descriptor) {
  char text[32] = {};
  const ssize_t got = ::pread(descriptor, text, sizeof text - 1, 0);
  if (got <= 0) return {};
  std::string pid(text, static_cast<std::size_t>(got));
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid;
}

void write_pid(int descriptor) {
  const std::string pid = std::to_string(::getpid()) + "\n";
  // The pid is for the message of a refused second run only: a failure to write it loses nothing.
  if (::ftruncate(descriptor, 0) == 0) (void)!::pwrite(descriptor, pid.data(), pid.size(), 0);
}

}  // namespace

FolderLock::FolderLock(const std::filesystem::path& folder) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw io_error("create the folder", folder, ec.value());
  const std::filesystem::path file = folder / folder_lock_name;
  descriptor_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (descriptor_ < 0) throw io_error("lock the folder", folder, errno);
  int result = 0;
  do {
    result = ::flock(descriptor_, LOCK_EX | LOCK_NB);
  } while (result != 0 && errno == EINTR);
  if (result == 0) {
    write_pid(descriptor_);
    return;
  }
  const int error = errno;
  const std::string holder = holder_of(descriptor_);
  ::close(descriptor_);
  descriptor_ = -1;
  if (error != EWOULDBLOCK) throw io_error("lock the folder", folder, error);
  throw FolderInUse("output directory '" + folder.string() + "' is in use by another cfq run" +
                    (holder.empty() ? std::string() : " (pid " + holder + ")") +
                    ": wait for it to end, or give another output directory");
}

void FolderLock::release() {
  if (descriptor_ >= 0) ::close(descriptor_);
  descriptor_ = -1;
}

FolderLock::~FolderLock() {
  release();
}

}  // namespace cfq::core
