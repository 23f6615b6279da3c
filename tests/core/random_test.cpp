#include <gtest/gtest.h>

#include <set>

#include "saferpath/random.h"

namespace saferpath {
namespace {

TEST(DeriveSeed, StableAndDistinct) {
  // Golden values, computed independently (Python: FNV-1a 64 of the name, then SplitMix64 of
  // seed + golden-ratio * (hash | 1)). The derivation must never change, or saved results
  // stop being reproducible.
  EXPECT_EQ(derive_seed(0, "pipeline.refiner"), 17064042865808879726ULL);
  EXPECT_EQ(derive_seed(42, "trial/3/pipeline.mapper"), 11778703919296654641ULL);
  std::set<std::uint64_t> seen;
  for (std::uint64_t s = 0; s < 50; ++s)
    for (const char* name : {"pipeline.guidance", "pipeline.mapper", "pipeline.refiner", "a", "b"})
      seen.insert(derive_seed(s, name));
  EXPECT_EQ(seen.size(), 250u);
}

}  // namespace
}  // namespace saferpath
