// FNV-1a, 64 bits: the checksum of run records and the hash of names in derived seeds. Not cryptographic: it
// catches the edits and truncations that a corrupt or hand-edited file shows.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace cfq::core {

// The hash of `text` continued from `hash`: fnv1a_continue(fnv1a(a), b) == fnv1a(a + b), for data in pieces.
[[nodiscard]] constexpr std::uint64_t fnv1a_continue(std::uint64_t hash, std::string_view text) {
  for (const char c : text) hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001B3ULL;
  return hash;
}

[[nodiscard]] constexpr std::uint64_t fnv1a(std::string_view text) {
  return fnv1a_continue(0xCBF29CE484222325ULL, text);
}

// CRC-32 (ISO 3309, as PNG chunks carry it) of `text`.
[[nodiscard]] constexpr std::uint32_t crc32(std::string_view text) {
  std::uint32_t c = 0xFFFFFFFFU;
  for (const char ch : text) {
    c ^= static_cast<unsigned char>(ch);
    for (int k = 0; k < 8; ++k) c = (c & 1U) != 0 ? 0xEDB88320U ^ (c >> 1U) : c >> 1U;
  }
  return c ^ 0xFFFFFFFFU;
}

// A hash as 16 hex digits: the folder names of caches and Best-Q references, the digests in fingerprints.
[[nodiscard]] inline std::string hex(std::uint64_t hash) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

}  // namespace cfq::core
