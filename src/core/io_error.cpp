#include "cfq/core/io_error.hpp"

#include <cerrno>
#include <cstring>

namespace cfq::core {

IoError io_error(const std::string& action, const std::filesystem::path& path, int error_number) {
  std::string reason = error_number != 0 ? std::strerror(error_number) : "unknown error";
  if (error_number == ENOSPC) reason += " (ENOSPC)";
  if (error_number == EACCES) reason += " (EACCES)";
  if (error_number == EROFS) reason += " (EROFS)";
  if (error_number == ENOENT) reason += " (ENOENT)";
  return IoError("cannot " + action + " '" + path.string() + "': " + reason);
}

}  // namespace cfq::core
