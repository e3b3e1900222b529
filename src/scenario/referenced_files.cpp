#include "cfq/scenario/referenced_files.hpp"

#include <array>
#include <cstdio>
#include <fstream>
#include <string_view>

#include "cfq/core/checksum.hpp"

namespace cfq::scenario {

namespace {

// FNV-1a over the raster's geometry and cells: two rasters with the same digest have the same obstacles.
std::uint64_t digest(const Raster& r) {
  std::array<char, 128> header{};
  const int length = std::snprintf(header.data(), header.size(), "%.17g %.17g %.17g %d %d %d", r.origin.x(),
                                   r.origin.y(), r.resolution, r.width, r.height, r.outside_set ? 1 : 0);
  const std::string_view cells(reinterpret_cast<const char*>(r.occupied.data()), r.occupied.size());
  return core::fnv1a_continue(core::fnv1a(std::string_view(header.data(), static_cast<std::size_t>(length))),
                              cells);
}

std::uint64_t digest(const LabelImage& image) {
  const std::string size = std::to_string(image.width) + " " + std::to_string(image.height);
  const std::string_view levels(reinterpret_cast<const char*>(image.levels.data()), image.levels.size());
  return core::fnv1a_continue(core::fnv1a(size), levels);
}

// The file's bytes in 64 KiB chunks; a file that cannot be read digests as "unreadable" (the run reports it).
std::string file_digest(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "unreadable";
  std::uint64_t hash = core::fnv1a("");
  std::array<char, 65536> chunk{};
  while (in) {
    in.read(chunk.data(), chunk.size());
    hash = core::fnv1a_continue(hash, std::string_view(chunk.data(), static_cast<std::size_t>(in.gcount())));
  }
  return core::hex(hash);
}

}  // namespace

std::string referenced_content(const Scenario& s) {
  std::string text;
  const auto line = [&](std::string_view kind, const std::string& path, const std::string& value) {
    text += std::string(kind) + ' ' + path + ' ' + value + '\n';
  };
  if (!s.world.map_file.empty() && s.world.raster)
    line("map", s.world.map_file, core::hex(digest(*s.world.raster)));
  if (s.world.keepout) line("keepout", s.world.keepout_file, core::hex(digest(*s.world.keepout)));
  for (const Patch& patch : s.world.ground.patches) {
    if (patch.mask) line("mask", patch.mask->file, core::hex(digest(patch.mask->pixels)));
  }
  if (s.macro_states.kind == MacroKind::labels)
    line("labels", s.macro_states.labels_file, core::hex(digest(s.macro_states.labels)));
  if (s.learning.flow.source == FlowSource::file)
    line("flow", s.learning.flow.file, file_digest(s.learning.flow.file));
  return text;
}

}  // namespace cfq::scenario
