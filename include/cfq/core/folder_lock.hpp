// An exclusive lock on an output folder, so that two runs writing one folder cannot interleave: the second is
// refused with the holder's pid instead of deleting the first one's records (docs/reliability.md). The lock
// is flock(2) on FOLDER/.cfq-lock: the kernel releases it when its holder ends, however it ends, so a lock
// file left by a run killed with SIGKILL is stale and simply taken.
#pragma once

#include <filesystem>
#include <stdexcept>

namespace cfq::core {

// Another live process holds the folder (exit 2 in the CLI).
class FolderInUse : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class FolderLock {
 public:
  // Creates the folder when needed. Throws FolderInUse when another process holds it, IoError when the lock
  // file cannot be made.
  explicit FolderLock(const std::filesystem::path& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  // Lets the folder go before the lock is destroyed (idempotent).
  void release();

 private:
  int descriptor_ = -1;
};

// The name of the lock file in a folder; an output's own files never take it.
inline constexpr const char* folder_lock_name = ".cfq-lock";

}  // namespace cfq::core
