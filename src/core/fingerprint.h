#pragma once
//! A 64-bit fingerprint of a file's bytes, the same on every platform: it tells whether a file opened
//! again is the one a link was made from (not a cryptographic hash).

#include <cstdint>
#include <string_view>

namespace ddg {

//! The fingerprint of `bytes`: 64-bit little-endian words, each mixed in by a rotation and an odd
//! multiplier, the length and the last partial word too, then splitmix64's finaliser.
inline std::uint64_t fingerprint(std::string_view bytes) {
  auto mix = [](std::uint64_t h, std::uint64_t word) {
    h ^= word;
    return ((h << 27) | (h >> 37)) * 0x9E3779B97F4A7C15ull;
  };
  std::uint64_t h = mix(0xCBF29CE484222325ull, bytes.size());
  std::size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    std::uint64_t word = 0;
    for (int k = 0; k < 8; ++k)
      word |= std::uint64_t(std::uint8_t(bytes[i + std::size_t(k)]))
              << (8 * k);  // one load where bytes are little-endian
    h = mix(h, word);
  }
  std::uint64_t tail = 0;
  for (std::size_t k = 0; k < 8 && i + k < bytes.size(); ++k)
    tail |= std::uint64_t(std::uint8_t(bytes[i + k])) << (8 * k);
  h = mix(h, tail);
  h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
  h = (h ^ (h >> 27)) * 0x94D049BB133111EBull;
  return h ^ (h >> 31);
}

}  // namespace ddg
