// FNV-1a, 64 bits: the checksum of run records and the hash of names in derived seeds. Not cryptographic: it
// catches the edits and truncations that a corrupt or hand-edited file shows.
#pragma once

#include <cstdint>
#include <string_view>

namespace cfq::core {

[[nodiscard]] constexpr std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t hash = 0xCBF29CE484222325ULL;
  for (const char c : text) hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001B3ULL;
  return hash;
}

}  // namespace cfq::core
