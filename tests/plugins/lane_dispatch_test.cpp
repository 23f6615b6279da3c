// simd::run_widest_first and simd::run_split: which version takes which items.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "cpu_features.h"
#include "lane_dispatch.h"

namespace saferpath::simd {
namespace {

// A version of L lanes that marks the items it does with L and does count - count % L of them.
auto version(std::vector<int>& owner, int lanes) {
  return [&owner, lanes](std::size_t first, std::size_t n) {
    const std::size_t done = n - n % static_cast<std::size_t>(lanes);
    for (std::size_t i = first; i < first + done; ++i) owner[i] += lanes;
    return done;
  };
}

TEST(LaneDispatch, EveryItemIsDoneOnceByTheWidestVersionThatFits) {
  for (std::size_t count : {0u, 1u, 3u, 4u, 7u, 8u, 13u, 21u}) {
    std::vector<int> owner(count, 0);
    const LaneSplit split = run_widest_first(count, version(owner, 8), version(owner, 4), version(owner, 1));
    const std::size_t wide = cpu_has_avx512f() ? count - count % 8 : 0;
    const std::size_t narrow = cpu_has_avx2() ? (count - wide) - (count - wide) % 4 : 0;
    EXPECT_EQ(split.wide, wide) << count;
    EXPECT_EQ(split.narrow, narrow) << count;
    for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(owner[i], i < wide ? 8 : i < wide + narrow ? 4 : 1) << i;
  }
}

TEST(LaneDispatch, AVersionThatDoesNothingLeavesItsItemsToTheNext) {
  std::vector<int> owner(13, 0);
  const auto none = [](std::size_t, std::size_t) { return std::size_t{0}; };
  const LaneSplit split = run_widest_first(owner.size(), none, none, version(owner, 1));
  EXPECT_EQ(split.vectorised(), 0u);
  for (int o : owner) EXPECT_EQ(o, 1);
}

TEST(LaneDispatch, RunSplitKeepsTheLayoutAndRefusesAVersionThatFallsShort) {
  std::vector<int> first_pass(21, 0), second_pass(21, 0);
  const LaneSplit split = run_widest_first(21, version(first_pass, 8), version(first_pass, 4), version(first_pass, 1));
  run_split(split, 21, version(second_pass, 8), version(second_pass, 4), version(second_pass, 1));
  EXPECT_EQ(first_pass, second_pass);
  const auto none = [](std::size_t, std::size_t) { return std::size_t{0}; };
  if (split.vectorised() > 0) {
    EXPECT_THROW(run_split(split, 21, none, none, version(second_pass, 1)), std::logic_error);
  }
  const auto lazy_portable = [](std::size_t, std::size_t) { return std::size_t{0}; };
  EXPECT_THROW(run_widest_first(5, none, none, lazy_portable), std::logic_error);
}

}  // namespace
}  // namespace saferpath::simd
