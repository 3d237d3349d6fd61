#pragma once
// FNV-1a 64-bit hash of bytes as 16 hex digits: identifies inputs (a scene as run, a particle
// file) in provenance records and checks checkpoints for corruption. Not a cryptographic hash.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace sphst {

// The hash of bytes fed in pieces: add() them in order, then hex().
class ContentHash {
 public:
  void add(std::string_view bytes) {
    for (unsigned char byte : bytes) hash_ = (hash_ ^ byte) * 1099511628211ull;  // FNV-1a prime
  }
  std::string hex() const {
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash_));
    return hex;
  }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;  // FNV-1a offset basis
};

inline std::string content_hash(std::string_view bytes) {
  ContentHash hash;
  hash.add(bytes);
  return hash.hex();
}

}  // namespace sphst
