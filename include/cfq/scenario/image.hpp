// Map images as ROS map_server and Nav2 read them: PGM (plain P2, binary P5, 8 or 16 bit) by our own reader,
// PNG (grey, grey + alpha, RGB, RGBA) through stb_image. Each pixel is reduced to what Nav2's map_io uses:
// the mean of its colour channels as a shade in [0, 1], and its alpha.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "cfq/scenario/pgm.hpp"

namespace cfq::scenario {

// The largest map image read, PGM or PNG, is the PGM reader's limit (8192 x 8192 pixels, docs/maps.md).
inline constexpr long long max_image_pixels = static_cast<long long>(max_pgm_pixels);
inline constexpr long long max_image_file_bytes = max_pgm_file_bytes;

struct MapImage {
  int width = 0;
  int height = 0;
  bool has_alpha = false;
  int colours = 1;                  // colour channels: 1 grey, 3 RGB
  std::vector<float> shade;         // row-major, row 0 at the TOP; mean of the colour channels in [0, 1]
  std::vector<std::uint8_t> alpha;  // row-major; 255 = opaque (all 255 without an alpha channel)
};

// Reads a PGM or PNG file, told apart by its first bytes. Throws std::runtime_error with the reason when the
// file is missing, too large, of another format or malformed.
[[nodiscard]] MapImage read_map_image(const std::filesystem::path& file);

}  // namespace cfq::scenario
