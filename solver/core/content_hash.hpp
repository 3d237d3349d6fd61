#pragma once
// FNV-1a 64-bit hash of bytes as 16 hex digits: identifies inputs (a scene as run, a particle
// file) in provenance records. Not a cryptographic hash.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace sphst {

inline std::string content_hash(std::string_view bytes) {
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a offset basis ...
  for (unsigned char byte : bytes) hash = (hash ^ byte) * 1099511628211ull;  // ... and prime
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

}  // namespace sphst
