#pragma once
// Deterministic seeding: every random stream derives from the run seed and a stable name.

#include <cstdint>
#include <string_view>

namespace saferpath {

// A seed for the stream `name` (e.g. "trial/3/pipeline.refiner") derived from `seed`.
// Stable across platforms, runs and thread counts (FNV-1a of the name mixed by SplitMix64).
std::uint64_t derive_seed(std::uint64_t seed, std::string_view name);

}  // namespace saferpath
