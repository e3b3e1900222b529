// A libFuzzer target for cfq's readers of untrusted input (-DCFQ_FUZZ=ON with clang; docs/reliability.md).
// The first byte chooses the reader, the rest is its input:
//   0  a scenario file (YAML, includes, variants, validation against the lattice)
//   1  a PGM image, 2  a PNG image (both through the map-image reader)
//   3  a ROS map YAML naming a small image
//   4  a run record, 5  a Best-Q record
// An input error (a ScenarioError or std::runtime_error with a message) is the expected answer; a crash, a
// sanitizer report, a hang or an unbounded allocation is a finding.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "cfq/experiment/best_q_record.hpp"
#include "cfq/experiment/run_record.hpp"
#include "cfq/scenario/error.hpp"
#include "cfq/scenario/image.hpp"
#include "cfq/scenario/loader.hpp"

namespace {

const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    auto path = std::filesystem::temp_directory_path() / ("cfq-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    // A small valid image for map YAMLs to name.
    std::ofstream(path / "tiny.pgm", std::ios::binary) << "P2\n4 4\n255\n254 254 254 254\n254 0 0 254\n"
                                                          "254 254 254 254\n254 254 254 254\n";
    return path;
  }();
  return dir;
}

std::filesystem::path write(const std::string& name, const std::string& bytes) {
  const auto file = scratch() / name;
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  return file;
}

void read(std::uint8_t reader, const std::string& input) {
  switch (reader % 6) {
    case 0:
      (void)cfq::scenario::load_scenarios(write("scenario.yaml", input));
      break;
    case 1:
      (void)cfq::scenario::read_map_image(write("image.pgm", input));
      break;
    case 2:
      (void)cfq::scenario::read_map_image(write("image.png", "\x89PNG\r\n\x1a\n" + input));
      break;
    case 3:
      write("map.yaml", input);
      (void)cfq::scenario::load_scenarios(write("with-map.yaml",
                                                "name: m\nworld: {map: map.yaml}\n"
                                                "goal: {rect: [0, 0, 0.5, 0.5]}\n"));
      break;
    case 4:
      (void)cfq::experiment::load_record(0, 0, cfq::experiment::record_shape(120, 25, 30, 1000),
                                         write("run-00000.txt", input));
      break;
    default:
      (void)cfq::experiment::load_best_q_record(0, 0, write("best-q-00000.txt", input));
      break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  try {
    read(data[0], std::string(reinterpret_cast<const char*>(data + 1), size - 1));
  } catch (const cfq::scenario::ScenarioError& e) {
    // Every input error is one line.
    if (std::string(e.what()).find('\n') != std::string::npos) __builtin_trap();
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
