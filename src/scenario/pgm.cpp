#include "cfq/scenario/pgm.hpp"

#include "cfq/core/read_file.hpp"

#include <cctype>
#include <fstream>
#include <iterator>
#include <string>

namespace cfq::scenario {

namespace {

class Cursor {
 public:
  explicit Cursor(const std::string& bytes) : bytes_(bytes) {}

  // Skips white space and '#' comments, then reads a decimal number.
  long long header_number() {
    skip_space_and_comments();
    long long value = 0;
    bool any = false;
    while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_]))) {
      value = value * 10 + (bytes_[pos_++] - '0');
      any = true;
      if (value > 1'000'000'000) throw std::runtime_error("header number too large");
    }
    if (!any) throw std::runtime_error("truncated or malformed header");
    return value;
  }

  void skip_single_space() {
    if (pos_ >= bytes_.size() || !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
      throw std::runtime_error("malformed header");
    }
    ++pos_;
  }

  [[nodiscard]] std::size_t position() const { return pos_; }

  // Nothing but white space and comments from here to the end.
  [[nodiscard]] bool at_end() {
    skip_space_and_comments();
    return pos_ == bytes_.size();
  }

 private:
  void skip_space_and_comments() {
    while (pos_ < bytes_.size()) {
      if (bytes_[pos_] == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
        ++pos_;
      } else {
        return;
      }
    }
  }

  const std::string& bytes_;
  std::size_t pos_ = 2;
};

}  // namespace

GreyImage read_pgm(const std::filesystem::path& file) {
  return parse_pgm(core::read_regular_file(file, max_pgm_file_bytes), file.string());
}

GreyImage parse_pgm(const std::string& bytes, const std::string& name) {
  static const std::string trailing_data =
      "more pixel data than its header's width x height (the header's size does not match the data)";
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '2' && bytes[1] != '5')) {
    throw std::runtime_error("'" + name + "' is not a PGM image (P2 or P5)");
  }
  try {
    Cursor cursor(bytes);
    GreyImage image;
    image.width = static_cast<int>(cursor.header_number());
    image.height = static_cast<int>(cursor.header_number());
    image.max_value = static_cast<int>(cursor.header_number());
    if (image.width <= 0 || image.height <= 0) throw std::runtime_error("empty image");
    if (image.max_value <= 0 || image.max_value > 65535) throw std::runtime_error("max value out of range");
    const std::size_t count = static_cast<std::size_t>(image.width) * image.height;
    if (count > max_pgm_pixels) throw std::runtime_error("image too large");
    image.pixels.resize(count);
    if (bytes[1] == '2') {
      for (std::uint16_t& p : image.pixels) {
        const long long v = cursor.header_number();
        if (v > image.max_value) throw std::runtime_error("pixel above max value");
        p = static_cast<std::uint16_t>(v);
      }
      if (!cursor.at_end()) throw std::runtime_error(trailing_data);
      return image;
    }
    cursor.skip_single_space();
    const std::size_t bytes_per_pixel = image.max_value > 255 ? 2 : 1;
    const std::size_t start = cursor.position();
    if (bytes.size() < start + count * bytes_per_pixel) throw std::runtime_error("truncated pixel data");
    // Raw pixels have no separators: bytes beyond width x height other than a final line break mean the
    // header's size is wrong (an image read with one column too few came out sheared).
    for (std::size_t k = start + count * bytes_per_pixel; k < bytes.size(); ++k)
      if (!std::isspace(static_cast<unsigned char>(bytes[k]))) throw std::runtime_error(trailing_data);
    for (std::size_t i = 0; i < count; ++i) {
      const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(bytes[start + k]); };
      const unsigned v = bytes_per_pixel == 1 ? byte(i) : (byte(2 * i) << 8U) | byte(2 * i + 1);
      if (v > static_cast<unsigned>(image.max_value)) throw std::runtime_error("pixel above max value");
      image.pixels[i] = static_cast<std::uint16_t>(v);
    }
    return image;
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("'" + name + "' is not a valid PGM image: " + e.what());
  }
}

void write_pgm(const std::filesystem::path& file, const GreyImage& image) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + file.string() + "'");
  out << "P5\n" << image.width << ' ' << image.height << "\n255\n";
  for (const std::uint16_t p : image.pixels) {
    out.put(static_cast<char>(image.max_value == 255 ? p : p * 255 / image.max_value));
  }
  if (!out) throw std::runtime_error("cannot write '" + file.string() + "'");
}

}  // namespace cfq::scenario
