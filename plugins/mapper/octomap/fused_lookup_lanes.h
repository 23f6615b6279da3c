#pragma once
// The one definition of the batch fusion (fused_lookup.h), a template over the lane operations
// of plugins/simd/lanes_one.h, instantiated with one lane (fused_lookup.cpp), AVX2 and AVX-512.
// Uses nothing but the lane operations and plain arithmetic, with internal linkage (see
// lanes_one.h for why). OctomapScoreField::memory_score() and fuse() are the per-point
// statement of the same arithmetic; a test holds them bit-identical.

#include <cstddef>

#include "fused_lookup.h"

namespace saferpath::octomap_memory {
namespace {  // NOLINT(google-build-namespaces): one private copy per instruction set, on purpose

template <class V>
std::size_t fuse_lanes(const FusedLookUp& in, const double* xy, std::size_t count, const double* current,
                       const double* in_view, double* scores) {
  using D = typename V::D;
  using M = typename V::M;
  using I = typename V::I;
  using F = typename V::F;
  constexpr std::size_t L = V::kLanes;

  const D cx = V::set(in.capture_x), cy = V::set(in.capture_y), c = V::set(in.cos), s = V::set(in.sin);
  const D ox = V::set(in.origin_x), oy = V::set(in.origin_y), res = V::set(in.resolution);
  const D zero = V::set(0.0), one = V::set(1.0), half = V::set(0.5), minus_half = V::set(-0.5);
  const D infinity = V::set(__builtin_huge_val());
  const D u_edge = V::set(in.cols - 0.5), v_edge = V::set(in.rows - 0.5);
  const D u_max = V::set(in.cols - 1.0), v_max = V::set(in.rows - 1.0);
  const I u_last = V::set_int(in.cols > 2 ? in.cols - 2 : 0), v_last = V::set_int(in.rows > 2 ? in.rows - 2 : 0);
  const int u_step = in.cols > 1 ? 1 : 0;
  const I stride = V::set_int(static_cast<int>(in.stride));
  const I v_step = V::set_int(in.rows > 1 ? static_cast<int>(in.stride) : 0);
  const M in_view_max = V::mask(in.in_view_max), unobserved_current = V::mask(in.unobserved_current);
  const D unobserved_value = V::set(in.unobserved_value);

  const std::size_t done = count - count % L;
  for (std::size_t i = 0; i < done; i += L) {
    D x, y;
    V::load_points(xy + 2 * i, x, y);
    // Odometry coordinates, then continuous cell coordinates (cell centres at integers).
    const D qx = V::sub(V::add(cx, V::mul(c, x)), V::mul(s, y));
    const D qy = V::add(V::add(cy, V::mul(s, x)), V::mul(c, y));
    const D u = V::div(V::sub(qx, ox), res), v = V::div(V::sub(qy, oy), res);
    const M inside =
        V::both(V::both(V::gt(u, minus_half), V::lt(u, u_edge)), V::both(V::gt(v, minus_half), V::lt(v, v_edge)));
    // Clamped (NaN-safe) to the cell centres: the bilinear corners, and an in-range index for
    // the known flag of lanes outside the grid (masked off by `inside`).
    const D uc = V::select(V::ge(u, zero), V::select(V::le(u, u_max), u, u_max), zero);
    const D vc = V::select(V::ge(v, zero), V::select(V::le(v, v_max), v, v_max), zero);
    // The nearest cell (std::lround for c > -0.5: whole part, plus one from a half up).
    const I uw = V::truncate(uc), vw = V::truncate(vc);
    const D uwd = V::to_double(uw), vwd = V::to_double(vw);
    const I un = V::truncate(V::select(V::ge(V::sub(uc, uwd), half), V::add(uwd, one), uwd));
    const I vn = V::truncate(V::select(V::ge(V::sub(vc, vwd), half), V::add(vwd, one), vwd));
    F known_flag, unused;
    V::gather_pairs(in.known, V::add_int(V::mul_int(vn, stride), un), u_step, known_flag, unused);
    const M known = V::both(inside, V::gt(V::widen(known_flag), half));
    // Bilinear over the cell centres.
    const I u0 = V::min_int(uw, u_last), v0 = V::min_int(vw, v_last);
    const D fu = V::sub(uc, V::to_double(u0)), fv = V::sub(vc, V::to_double(v0));
    const I index = V::add_int(V::mul_int(v0, stride), u0);
    F s00, s10, s01, s11;
    V::gather_pairs(in.score, index, u_step, s00, s10);
    V::gather_pairs(in.score, V::add_int(index, v_step), u_step, s01, s11);
    const D gu = V::sub(one, fu), gv = V::sub(one, fv);
    const D top = V::add(V::mul(gu, V::widen(s00)), V::mul(fu, V::widen(s10)));
    const D bottom = V::add(V::mul(gu, V::widen(s01)), V::mul(fu, V::widen(s11)));
    const D remembered = V::add(V::mul(gv, top), V::mul(fv, bottom));
    // The fusion rules of OctomapScoreField::fuse().
    const D now = V::loadu(current + i);
    const M seen = V::gt(V::loadu(in_view + i), half);
    const D in_view_score = V::select(V::both(V::both(known, in_view_max), V::gt(remembered, now)), remembered, now);
    const D unseen_score = V::select(known, remembered, V::select(unobserved_current, now, unobserved_value));
    const M finite = V::both(V::lt(V::abs(x), infinity), V::lt(V::abs(y), infinity));
    V::storeu(scores + i, V::select(finite, V::select(seen, in_view_score, unseen_score), one));
  }
  return done;
}

}  // namespace
}  // namespace saferpath::octomap_memory
