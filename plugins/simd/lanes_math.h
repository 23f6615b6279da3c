#pragma once
// Elementary functions written in the lane operations of lanes_one.h, so that every
// instruction set computes the same bits (libm's functions differ between their FMA and
// non-FMA variants, and have no lane versions with the same results).

#include <cstddef>

namespace saferpath::simd {
namespace {  // NOLINT: a private copy per translation unit, on purpose (lanes_one.h)

// lane_atan2(y, x) = atan2(y, x) in (-pi, pi] for finite y, x (|error| < 1e-15; atan2(+-0, +0) = +-0,
// atan2(+-0, -0) = +-pi; two infinite arguments give NaN, NaN gives NaN).
// Method: t = min(|x|, |y|) / max(|x|, |y|) in [0, 1]; above tan(pi/8), atan t = pi/4 +
// atan((t - 1) / (t + 1)), so the argument u has |u| <= tan(pi/8) = 0.4142; atan u =
// u sum_k (-1)^k u^2k / (2k + 1), 23 terms (u^2 <= 0.1716: the first term left out is below
// 1e-19 of the sum); then the octant: pi/2 - r when |y| > |x|, pi - r when x is negative
// (sign bit), and the sign of y.
template <class V>
typename V::D lane_atan2(typename V::D y, typename V::D x) {
  using D = typename V::D;
  constexpr double kPi = 3.14159265358979323846, kTanPiOver8 = 0.41421356237309504880;
  constexpr int kTerms = 23;
  const D zero = V::set(0.0), one = V::set(1.0);
  const D ax = V::abs(x), ay = V::abs(y);
  const auto steep = V::gt(ay, ax);
  const D lo = V::select(steep, ax, ay), hi = V::select(steep, ay, ax);
  const D t = V::select(V::eq(hi, zero), zero, V::div(lo, hi));  // NaN stays NaN
  const auto past = V::gt(t, V::set(kTanPiOver8));
  const D u = V::select(past, V::div(V::sub(t, one), V::add(t, one)), t);
  const D z = V::mul(u, u);
  D series = V::set(((kTerms - 1) % 2 == 0 ? 1.0 : -1.0) / (2 * (kTerms - 1) + 1));
  for (int k = kTerms - 2; k >= 0; --k) series = V::add(V::mul(series, z), V::set((k % 2 == 0 ? 1.0 : -1.0) / (2 * k + 1)));
  D r = V::add(V::select(past, V::set(kPi / 4), zero), V::mul(u, series));
  r = V::select(steep, V::sub(V::set(kPi / 2), r), r);
  r = V::select(V::sign_mask(x), V::sub(V::set(kPi), r), r);
  return V::copysign(r, y);
}

}  // namespace
}  // namespace saferpath::simd
