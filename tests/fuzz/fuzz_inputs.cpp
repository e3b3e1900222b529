// A libFuzzer target for cfq's readers of untrusted input (-DCFQ_FUZZ=ON with clang; docs/reliability.md).
// The first byte chooses the reader, the rest is its input:
//   0  a scenario file (YAML, includes, variants, validation against the lattice)
//   1  a PGM image, 2  a PNG image (both through the map-image reader)
//   3  a ROS map YAML naming a small image
//   4  a run record, 5  a Best-Q record
//   6  a run record whose checksum is made to hold (the first line of the input gives DECISIONS BLOCKS, the
//      rest is the body), so that the parser and the checks behind the checksum are reached
//   7  a flow file over a 4 x 4 square8 lattice whose checksum is made to hold (the input is the values)
// An input error (a ScenarioError or std::runtime_error with a message) is the expected answer; a crash, a
// sanitizer report, a hang or an unbounded allocation is a finding.
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "cfq/core/checksum.hpp"
#include "cfq/discretisation/lattice.hpp"
#include "cfq/experiment/best_q_record.hpp"
#include "cfq/experiment/load.hpp"
#include "cfq/experiment/run_record.hpp"
#include "cfq/learning/compulsory_flow.hpp"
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

// A run record with the header's checksum recomputed over the fuzzer's counts and body.
std::string checksummed_record(const std::string& input) {
  const std::size_t line_end = input.find('\n');
  const std::string counts = input.substr(0, line_end);
  const std::string body = line_end == std::string::npos ? std::string() : input.substr(line_end + 1);
  long long decisions = 0;
  long long blocks = 0;
  std::sscanf(counts.c_str(), "%lld %lld", &decisions, &blocks);
  const auto block_count = static_cast<std::size_t>(std::max(0LL, blocks));
  return "cfq-run 5 0 0 " + std::to_string(decisions) + ' ' + std::to_string(blocks) + ' ' +
         std::to_string(cfq::experiment::record_checksum(0, 0, decisions, block_count, body)) + '\n' + body;
}

void read_flow(const std::string& values) {
  static const cfq::discretisation::Lattice lattice(cfq::scenario::LatticeKind::square8,
                                                    cfq::scenario::Rect{0, 0, 4, 4}, 4, 4);
  const std::string file = "cfq-flow 3 square8 4 4 8 17 0 " + std::to_string(cfq::core::fnv1a(values)) + '\n';
  (void)cfq::learning::CompulsoryFlow::load(write("flow.txt", file + values), lattice, 17.0,
                                            cfq::scenario::PiTfRule::safe);
}

void read(std::uint8_t reader, const std::string& input) {
  switch (reader % 8) {
    case 0:
      (void)cfq::experiment::load_scenarios(write("scenario.yaml", input));
      break;
    case 1:
      (void)cfq::scenario::read_map_image(write("image.pgm", input));
      break;
    case 2:
      (void)cfq::scenario::read_map_image(write("image.png", "\x89PNG\r\n\x1a\n" + input));
      break;
    case 3:
      write("map.yaml", input);
      (void)cfq::experiment::load_scenarios(write("with-map.yaml",
                                                  "name: m\nworld: {map: map.yaml}\n"
                                                  "goal: {rect: [0, 0, 0.5, 0.5]}\n"));
      break;
    case 4:
      (void)cfq::experiment::load_record(0, 0, cfq::experiment::record_shape(120, 25, 30, 1000),
                                         write("run-00000.txt", input));
      break;
    case 5:
      (void)cfq::experiment::load_best_q_record(0, 0, write("best-q-00000.txt", input));
      break;
    case 6:
      (void)cfq::experiment::load_record(0, 0, cfq::experiment::record_shape(120, 25, 30, 1000),
                                         write("run-00000.txt", checksummed_record(input)));
      break;
    default:
      read_flow(input);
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
