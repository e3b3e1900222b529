// Netpbm grey images (PGM, plain P2 and binary P5, 8 or 16 bits), the format of ROS map_server maps.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace cfq::scenario {

struct GreyImage {
  int width = 0;
  int height = 0;
  int max_value = 255;
  std::vector<std::uint16_t> pixels;  // row-major, row 0 at the TOP as in the file

  [[nodiscard]] std::uint16_t at(int col, int row) const {
    return pixels[static_cast<std::size_t>(row) * width + col];
  }
};

// The largest PGM read: in pixels (8192 x 8192), and in bytes (a plain P2 of that size with 16-bit values).
inline constexpr std::size_t max_pgm_pixels = 8192ULL * 8192ULL;
inline constexpr long long max_pgm_file_bytes = 512LL * 1024 * 1024;

// Throws std::runtime_error with the reason when the file is missing, not a regular file, too large or not a
// valid PGM.
[[nodiscard]] GreyImage read_pgm(const std::filesystem::path& file);
// The same from the file's bytes; `name` names it in errors.
[[nodiscard]] GreyImage parse_pgm(const std::string& bytes, const std::string& name);

// Writes a binary (P5) 8-bit PGM.
void write_pgm(const std::filesystem::path& file, const GreyImage& image);

}  // namespace cfq::scenario
