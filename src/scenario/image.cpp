#include "cfq/scenario/image.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "cfq/core/checksum.hpp"
#include "cfq/core/read_file.hpp"
#include "cfq/scenario/pgm.hpp"

#define STBI_ONLY_PNG
#define STBI_NO_STDIO
#define STBI_FAILURE_USERMSG
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-but-set-variable"
#endif
#include <stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace cfq::scenario {

namespace {

bool is_png(const std::string& bytes) {
  static constexpr unsigned char signature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < sizeof signature) return false;
  for (std::size_t i = 0; i < sizeof signature; ++i) {
    if (static_cast<unsigned char>(bytes[i]) != signature[i]) return false;
  }
  return true;
}

bool is_pgm(const std::string& bytes) {
  return bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '2' || bytes[1] == '5');
}

void check_size(const std::filesystem::path& file, long long width, long long height) {
  if (width <= 0 || height <= 0) throw std::runtime_error("'" + file.string() + "' is an empty image");
  if (width * height > max_image_pixels) {
    throw std::runtime_error("'" + file.string() + "' has " + std::to_string(width) + " x " +
                             std::to_string(height) + " pixels, above the limit of " +
                             std::to_string(max_image_pixels));
  }
}

MapImage from_pgm(const std::filesystem::path& file, const std::string& bytes) {
  const GreyImage grey = parse_pgm(bytes, file.string());
  check_size(file, grey.width, grey.height);
  MapImage image;
  image.width = grey.width;
  image.height = grey.height;
  image.shade.resize(grey.pixels.size());
  for (std::size_t i = 0; i < grey.pixels.size(); ++i)
    image.shade[i] = static_cast<float>(static_cast<double>(grey.pixels[i]) / grey.max_value);
  image.alpha.assign(grey.pixels.size(), 255);
  return image;
}

std::uint32_t big_endian(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 4; ++k) v = (v << 8U) | static_cast<unsigned char>(bytes[at + k]);
  return v;
}

std::uint32_t adler32(const char* data, std::size_t length) {
  std::uint32_t a = 1, b = 0;
  for (std::size_t i = 0; i < length; ++i) {
    a = (a + static_cast<unsigned char>(data[i])) % 65521U;
    b = (b + a) % 65521U;
  }
  return (b << 16U) | a;
}

// What stb_image does not check (it skips both): every chunk's CRC-32 and the Adler-32 of the image data, so
// that a corrupt file is refused rather than loaded with changed pixels; and image data that is there at all
// (an empty IDAT made stb_image pass a null pointer to memcpy). Throws std::runtime_error with the reason.
void check_png_integrity(const std::string& bytes, long long width, long long height) {
  std::size_t at = 8;
  std::string image_data;
  bool ended = false;
  for (int chunk = 0; !ended; ++chunk) {
    if (at + 12 > bytes.size()) throw std::runtime_error("it is truncated (no IEND chunk)");
    const std::uint32_t length = big_endian(bytes, at);
    if (length > bytes.size() - at - 12) throw std::runtime_error("a chunk runs past the end of the file");
    const std::string type = bytes.substr(at + 4, 4);
    if (chunk == 0 && type != "IHDR") throw std::runtime_error("its first chunk is not IHDR");
    if (core::crc32(std::string_view(bytes).substr(at + 4, 4 + length)) != big_endian(bytes, at + 8 + length))
      throw std::runtime_error("the CRC of its " + type + " chunk is wrong (the file is corrupt)");
    if (type == "IDAT") image_data.append(bytes, at + 8, length);
    ended = type == "IEND";
    at += 12 + length;
  }
  if (image_data.size() < 6) throw std::runtime_error("it holds no image data (an empty IDAT)");
  // The first buffer stb's inflater takes (it doubles it as needed): the size of one byte a pixel and a
  // filter byte a row, the usual grey map, so that a large map is not given the 16-bit RGBA worst case up
  // front.
  const long long guess = height * (1 + width);
  int inflated_length = 0;
  const std::unique_ptr<char, void (*)(void*)> inflated(
      stbi_zlib_decode_malloc_guesssize_headerflag(image_data.data(), static_cast<int>(image_data.size()),
                                                   static_cast<int>(std::min<long long>(guess, 1 << 30)),
                                                   &inflated_length, 1),
      stbi_image_free);
  if (!inflated) throw std::runtime_error("its image data does not inflate (the file is corrupt)");
  if (adler32(inflated.get(), static_cast<std::size_t>(inflated_length)) !=
      big_endian(image_data, image_data.size() - 4))
    throw std::runtime_error("the Adler-32 of its image data is wrong (the file is corrupt)");
}

MapImage from_png(const std::filesystem::path& file, const std::string& bytes) {
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int length = static_cast<int>(bytes.size());
  int width = 0;
  int height = 0;
  int channels = 0;
  if (stbi_info_from_memory(data, length, &width, &height, &channels) == 0)
    throw std::runtime_error("'" + file.string() + "' is not a valid PNG image: " + stbi_failure_reason());
  check_size(file, width, height);  // before decoding: the header alone says how much memory it takes
  try {
    check_png_integrity(bytes, width, height);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("'" + file.string() + "' is not a valid PNG image: " + e.what());
  }
  const std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
      stbi_load_from_memory(data, length, &width, &height, &channels, 0), stbi_image_free);
  if (!pixels)
    throw std::runtime_error("'" + file.string() + "' is not a valid PNG image: " + stbi_failure_reason());
  MapImage image;
  image.width = width;
  image.height = height;
  image.has_alpha = channels == 2 || channels == 4;
  const int colours = image.has_alpha ? channels - 1 : channels;
  image.colours = colours;
  const std::size_t count = static_cast<std::size_t>(width) * height;
  image.shade.resize(count);
  image.alpha.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const stbi_uc* p = pixels.get() + i * channels;
    double sum = 0.0;
    for (int c = 0; c < colours; ++c) sum += p[c];
    image.shade[i] = static_cast<float>(sum / colours / 255.0);
    image.alpha[i] = image.has_alpha ? p[channels - 1] : 255;
  }
  return image;
}

}  // namespace

MapImage read_map_image(const std::filesystem::path& file) {
  const std::string bytes = core::read_regular_file(file, max_image_file_bytes);
  if (is_png(bytes)) return from_png(file, bytes);
  if (is_pgm(bytes)) return from_pgm(file, bytes);
  throw std::runtime_error("'" + file.string() + "' is neither a PGM (P2, P5) nor a PNG image");
}

}  // namespace cfq::scenario
