#pragma once
// The one definition of ScalingObjective's per-sample arithmetic (scaling_kernels.h), a
// template over the lane operations of plugins/simd/lanes_one.h, each lane one sample:
// instantiated with one lane (scaling_kernels.cpp), AVX2 and AVX-512
// (scaling_kernels_avx2.cpp, scaling_kernels_avx512.cpp). Every lane evaluates the same IEEE
// operations in the same order as ScalingObjective's definition (scaling_objective.h) spells
// them out, so every version gives the same bits. Uses nothing but the lane operations and
// plain arithmetic, with internal linkage (lanes_one.h says why); the heading error's atan2 is
// simd::lane_atan2 (lanes_math.h), not libm's, for the same reason.

#include <cstddef>

#include "lanes_math.h"
#include "scaling_kernels.h"

namespace saferpath::refiner {
namespace {  // NOLINT: one private copy per instruction set, on purpose (lanes_one.h)

template <class V>
std::size_t scaling_geometry(const ScalingShape& s, const double* w, std::size_t count, double* scratch,
                             double* points, double* tracking, double* smooth) {
  using D = typename V::D;
  using M = typename V::M;
  constexpr std::size_t L = V::kLanes;
  const std::size_t n = s.poses, segments = n - 1, P = s.point_count;
  // Per pose (or segment) and lane: positions, segment directions, squared lengths, and 1 where
  // no segment up to this one has a length.
  double* const px = scratch;
  double* const py = px + n * L;
  double* const hx = py + n * L;
  double* const hy = hx + n * L;
  double* const len2 = hy + n * L;
  double* const lead = len2 + n * L;
  const D one = V::set(1.0), zero = V::set(0.0), tiny = V::set(1e-18);
  const D q_x = V::set(s.q_x), q_y = V::set(s.q_y), q_theta = V::set(s.q_theta);
  const std::size_t done = count - count % L;
  for (std::size_t g = 0; g < done; g += L) {
    // X_opt = W X_ref.
    D wx, wy;
    V::load_points(w + 2 * g, wx, wy);
    for (std::size_t k = 0; k < n; ++k) {
      V::storeu(px + k * L, V::mul(wx, V::set(s.gx[k])));
      V::storeu(py + k * L, V::mul(wy, V::set(s.gy[k])));
    }

    // Headings from the geometry: a segment longer than 1e-9 m has its own direction, a shorter
    // one inherits the direction before it, leading short ones the first long one's; with none,
    // everything keeps the first guidance heading.
    D fx = V::set(s.qx[0]), fy = V::set(s.qy[0]);
    M seen = V::mask(false);
    for (std::size_t k = 0; k < segments; ++k) {
      const D dx = V::sub(V::loadu(px + (k + 1) * L), V::loadu(px + k * L));
      const D dy = V::sub(V::loadu(py + (k + 1) * L), V::loadu(py + k * L));
      const D l2 = V::add(V::mul(dx, dx), V::mul(dy, dy));
      const M real = V::gt(l2, tiny);
      const D inv = V::div(one, V::sqrt(l2));
      fx = V::select(real, V::mul(dx, inv), fx);
      fy = V::select(real, V::mul(dy, inv), fy);
      seen = V::either(seen, real);
      V::storeu(hx + k * L, fx);
      V::storeu(hy + k * L, fy);
      V::storeu(len2 + k * L, l2);
      V::storeu(lead + k * L, V::select(seen, zero, one));
    }
    if (segments > 0) {
      // Backwards, carrying the direction of the nearest long segment at or after k.
      D cx = V::loadu(hx + (segments - 1) * L), cy = V::loadu(hy + (segments - 1) * L);
      for (std::size_t k = segments; k-- > 0;) {
        const D ox = V::loadu(hx + k * L), oy = V::loadu(hy + k * L);
        const M real = V::gt(V::loadu(len2 + k * L), tiny);
        cx = V::select(real, ox, cx);
        cy = V::select(real, oy, cy);
        const M leading = V::both(seen, V::eq(V::loadu(lead + k * L), one));
        V::storeu(hx + k * L, V::select(leading, cx, ox));
        V::storeu(hy + k * L, V::select(leading, cy, oy));
      }
    }
    // The heading of pose k: its segment's (the last pose: the last segment's).
    const auto direction = [&](std::size_t k, D& ux, D& uy) {
      if (segments == 0) {
        ux = fx;
        uy = fy;
        return;
      }
      const std::size_t j = k < segments ? k : segments - 1;
      ux = V::loadu(hx + j * L);
      uy = V::loadu(hy + j * L);
    };

    // Tracking sum_k q_x dx^2 + q_y dy^2 + q_theta dtheta^2 and smoothness sum_k |p_k+1 - p_k|^2.
    D tr = zero, sm = zero;
    for (std::size_t k = 0; k < n; ++k) {
      const D x = V::loadu(px + k * L), y = V::loadu(py + k * L);
      const D dx = V::sub(x, V::set(s.gx[k])), dy = V::sub(y, V::set(s.gy[k]));
      D ux, uy;
      direction(k, ux, uy);
      const D qx = V::set(s.qx[k]), qy = V::set(s.qy[k]);
      const D dth = simd::lane_atan2<V>(V::sub(V::mul(qx, uy), V::mul(qy, ux)), V::add(V::mul(qx, ux), V::mul(qy, uy)));
      tr = V::add(tr, V::add(V::add(V::mul(V::mul(q_x, dx), dx), V::mul(V::mul(q_y, dy), dy)),
                             V::mul(V::mul(q_theta, dth), dth)));
      if (k + 1 < n) {
        const D ex = V::sub(V::loadu(px + (k + 1) * L), x), ey = V::sub(V::loadu(py + (k + 1) * L), y);
        sm = V::add(sm, V::add(V::mul(ex, ex), V::mul(ey, ey)));
      }
    }
    V::storeu(tracking + g, tr);
    V::storeu(smooth + g, sm);

    // Tube stations as append_tube_points() places them: every pose from first_pose on, and the
    // interpolated stations inside each segment that ends at or after first_pose; at each, the
    // lateral points c + alpha n with n the left normal of the heading.
    double* const out = points + 2 * g * P;
    std::size_t i = 0;
    const auto station = [&](D cx, D cy, D ux, D uy) {
      const D nx = V::neg(uy), ny = ux;
      for (std::size_t j = 0; j < s.lateral_count; ++j) {
        const D alpha = V::set(s.lateral[j]);
        V::store_points(out + 2 * i * L, V::add(cx, V::mul(alpha, nx)), V::add(cy, V::mul(alpha, ny)));
        ++i;
      }
    };
    for (std::size_t k = 0; k < n; ++k) {
      const D x = V::loadu(px + k * L), y = V::loadu(py + k * L);
      D ux, uy;
      direction(k, ux, uy);
      if (k >= s.first_pose) station(x, y, ux, uy);
      if (k + 1 >= n || k + 1 < s.first_pose || s.interpolation <= 0) continue;
      const D dx = V::sub(V::loadu(px + (k + 1) * L), x), dy = V::sub(V::loadu(py + (k + 1) * L), y);
      const D sx = V::loadu(hx + k * L), sy = V::loadu(hy + k * L);
      for (int j = 1; j <= s.interpolation; ++j) {
        const D t = V::set(static_cast<double>(j) / (s.interpolation + 1));
        station(V::add(x, V::mul(t, dx)), V::add(y, V::mul(t, dy)), sx, sy);
      }
    }
  }
  return done;
}

template <class V>
std::size_t scaling_finish(const ScalingShape& s, const double* w, std::size_t count, const double* scores,
                           const double* tracking, const double* smooth, double* cost, double* max_score,
                           unsigned char* feasible) {
  using D = typename V::D;
  constexpr std::size_t L = V::kLanes;
  const std::size_t P = s.point_count;
  const D one = V::set(1.0), zero = V::set(0.0), limit = V::set(s.limit);
  const std::size_t done = count - count % L;
  for (std::size_t g = 0; g < done; g += L) {
    // The safety sum, the penalty sum of the excess over the limit, the points over it and the
    // largest score, in point order; without branches (the excess v - limit is > 0 exactly
    // when v > limit, and adding 0 to the non-negative penalty leaves it unchanged).
    D safety = zero, penalty = zero, overs = zero, highest = V::set(-1.0);
    const double* group = scores + g * P;
    for (std::size_t i = 0; i < P; ++i) {
      const D raw = V::loadu(group + i * L);
      const D v = V::select(V::eq(raw, raw), raw, one);  // NaN scores 1
      const D excess = V::sub(v, limit);
      const auto over = V::gt(excess, zero);
      safety = V::add(safety, v);
      highest = V::select(V::lt(highest, v), v, highest);
      overs = V::add(overs, V::select(over, one, zero));
      penalty = V::add(penalty, V::select(over, excess, zero));
    }
    D wx, wy;
    V::load_points(w + 2 * g, wx, wy);
    const D rx = V::sub(wx, one), ry = V::sub(wy, one);
    const D reg = V::add(V::mul(rx, rx), V::mul(ry, ry));
    // J = tracking + lambda_s safety + lambda_r |W - I|^2 + w_smooth smooth + w_pen penalty.
    const D J = V::add(V::add(V::add(V::add(V::loadu(tracking + g), V::mul(V::set(s.safety_weight), safety)),
                                     V::mul(V::set(s.regularization_weight), reg)),
                              V::mul(V::set(s.smoothness_weight), V::loadu(smooth + g))),
                       V::mul(V::set(s.penalty_weight), penalty));
    V::storeu(cost + g, J);
    V::storeu(max_score + g, highest);
    alignas(64) double over_counts[L];
    V::store(over_counts, overs);
    for (std::size_t k = 0; k < L; ++k) feasible[g + k] = P > 0 && over_counts[k] == 0.0 ? 1 : 0;
  }
  return done;
}

}  // namespace
}  // namespace saferpath::refiner
