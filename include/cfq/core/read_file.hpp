// Reading an input file whole, with a bound on its size: only regular files are read (never a device, a FIFO
// or a directory), and a file larger than the bound is refused before anything is allocated for it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace cfq::core {

// Throws std::runtime_error naming the file when it is not a regular file, cannot be opened or read, or has
// more than max_bytes bytes.
[[nodiscard]] std::string read_regular_file(const std::filesystem::path& file, long long max_bytes);
// The same checks, for a file then read as a stream; returns its size.
std::uintmax_t check_regular_file(const std::filesystem::path& file, long long max_bytes);

}  // namespace cfq::core
