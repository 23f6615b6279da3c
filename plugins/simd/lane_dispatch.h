#pragma once
// Running a computation that has a version per instruction set (lanes_*.h) over `count` items
// (points, samples): the one place that decides which version takes which items. Call sites
// pass the versions as callables f(first, n) that work on items [first, first + n) and return
// how many of them they did; nothing here is compiled per instruction set.

#include <cstddef>
#include <stdexcept>

#include "cpu_features.h"

namespace saferpath::simd {

// The widest vector version's lane count (AVX-512: 8 doubles), for scratch memory sized per lane.
constexpr std::size_t kMaxLanes = 8;

// Which version takes which items: AVX-512 [0, wide), AVX2 [wide, wide + narrow), the portable
// version the rest.
struct LaneSplit {
  std::size_t wide = 0, narrow = 0;
  std::size_t vectorised() const { return wide + narrow; }
};

// Runs the versions widest first: AVX-512 (where the CPU has it) is offered every item and does
// what it can (a multiple of 8, or none), AVX2 (where the CPU has it) is offered the rest, and
// `portable` must do whatever is left. Returns what the vector versions did, for a later pass
// over the same items that must keep the same layout (run_split). On other architectures only
// `portable` runs (the vector callables are never called, so they may name functions that only
// x86-64 builds define).
template <class Avx512, class Avx2, class Portable>
LaneSplit run_widest_first(std::size_t count, Avx512&& avx512, Avx2&& avx2, Portable&& portable) {
  LaneSplit split;
#if defined(__x86_64__) || defined(__i386__)
  if (cpu_has_avx512f()) split.wide = avx512(std::size_t{0}, count);
  if (cpu_has_avx2()) split.narrow = avx2(split.wide, count - split.wide);
#else
  (void)avx512;
  (void)avx2;
#endif
  const std::size_t rest = count - split.vectorised();
  if (portable(split.vectorised(), rest) != rest)
    throw std::logic_error("simd::run_widest_first: the portable version must do every item it is given");
  return split;
}

// Runs the versions on exactly `split` (from run_widest_first over the same items): each must do
// all of its share. Throws std::logic_error when one does not (its items would stay unwritten).
template <class Avx512, class Avx2, class Portable>
void run_split(const LaneSplit& split, std::size_t count, Avx512&& avx512, Avx2&& avx2, Portable&& portable) {
  bool ok = true;
#if defined(__x86_64__) || defined(__i386__)
  if (split.wide > 0) ok = avx512(std::size_t{0}, split.wide) == split.wide;
  if (split.narrow > 0) ok = avx2(split.wide, split.narrow) == split.narrow && ok;
#else
  (void)avx512;
  (void)avx2;
  ok = split.vectorised() == 0;
#endif
  const std::size_t rest = count - split.vectorised();
  ok = portable(split.vectorised(), rest) == rest && ok;
  if (!ok) throw std::logic_error("simd::run_split: a version did not do its share of the items");
}

}  // namespace saferpath::simd
