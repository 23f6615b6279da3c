#include "saferpath/random.h"

namespace saferpath {

std::uint64_t derive_seed(std::uint64_t seed, std::string_view name) {
  std::uint64_t hash = 1469598103934665603ULL;  // FNV-1a offset basis
  for (unsigned char c : name) {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  // SplitMix64 finaliser over the combination.
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (hash | 1ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace saferpath
