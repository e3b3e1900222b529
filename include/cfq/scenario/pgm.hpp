// Netpbm grey images (PGM, plain P2 and binary P5, 8 or 16 bits), the format of ROS map_server maps.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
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

// Throws std::runtime_error with the reason when the file is missing or not a valid PGM.
[[nodiscard]] GreyImage read_pgm(const std::filesystem::path& file);

// Writes a binary (P5) 8-bit PGM.
void write_pgm(const std::filesystem::path& file, const GreyImage& image);

}  // namespace cfq::scenario
