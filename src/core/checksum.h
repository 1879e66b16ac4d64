#pragma once
// The checksum of the project's binary files (vocabularies, maps): FNV-1a, 64 bits. Detects
// truncation and corruption; not a cryptographic hash.
#include <cstdint>
#include <string_view>

namespace df {

inline std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;  // the 64-bit FNV offset basis
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;  // the 64-bit FNV prime
  }
  return h;
}

}  // namespace df
