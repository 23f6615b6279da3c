#pragma once
// The one definition of the batch look-up (score_lookup.h), a template over the lane
// operations of plugins/simd/lanes_one.h: instantiated with one lane (score_lookup.cpp), AVX2
// and AVX-512 (score_lookup_avx2.cpp, score_lookup_avx512.cpp), bit-identical in every one.
// Uses nothing but the lane operations and plain arithmetic, with internal linkage (see
// lanes_one.h for why).

#include <cstddef>

#include "score_lookup.h"

namespace saferpath::tsm {
namespace {  // NOLINT(google-build-namespaces): one private copy per instruction set, on purpose

// GroundProjector::project() on lanes: the affine map to camera coordinates, the division by
// depth, then the lens (lens_model.h, the same template as the scalar version).
template <class V>
class LaneProjector {
 public:
  using D = typename V::D;
  using M = typename V::M;

  explicit LaneProjector(const ScoreLookUp& in)
      : a0_(V::set(in.projection.a[0])),
        a1_(V::set(in.projection.a[1])),
        a2_(V::set(in.projection.a[2])),
        a3_(V::set(in.projection.a[3])),
        a4_(V::set(in.projection.a[4])),
        a5_(V::set(in.projection.a[5])),
        a6_(V::set(in.projection.a[6])),
        a7_(V::set(in.projection.a[7])),
        a8_(V::set(in.projection.a[8])),
        fov_(V::set(in.projection.fov_r2)),
        one_(V::set(1.0)),
        min_depth_(V::set(1e-6)),
        lens_(in.projection.lens) {}

  // Pixel (pu, pv) of the ground points (x, y); `front`: in front of the camera (Z > 1e-6, NaN
  // false), `in_fov`: inside the undistorted field of view.
  void project(D x, D y, D& pu, D& pv, M& front, M& in_fov) const {
    const D X = V::add(V::add(V::mul(a0_, x), V::mul(a1_, y)), a2_);
    const D Y = V::add(V::add(V::mul(a3_, x), V::mul(a4_, y)), a5_);
    const D Z = V::add(V::add(V::mul(a6_, x), V::mul(a7_, y)), a8_);
    front = V::gt(Z, min_depth_);
    const D inv = V::div(one_, V::select(front, Z, one_));
    const LensPoint<V> p = through_lens(lens_, V::mul(X, inv), V::mul(Y, inv));
    pu = p.u;
    pv = p.v;
    in_fov = V::le(p.r2, fov_);
  }

 private:
  D a0_, a1_, a2_, a3_, a4_, a5_, a6_, a7_, a8_, fov_;
  D one_, min_depth_;
  LensTerms<V> lens_;
};

// Scores points [0, count - count % V::kLanes) and returns how many that is.
template <class V>
std::size_t score_lanes(const ScoreLookUp& in, const double* xy, std::size_t count, double* scores) {
  using D = typename V::D;
  using M = typename V::M;
  using I = typename V::I;
  using F = typename V::F;
  constexpr std::size_t L = V::kLanes;

  const LaneProjector<V> projector(in);
  const D one = V::set(1.0), zero = V::set(0.0);
  const D infinity = V::set(__builtin_huge_val());
  const D w = V::set(in.width), h = V::set(in.height);
  const D lo_edge = V::set(-0.5), u_edge = V::sub(w, V::set(0.5)), v_edge = V::sub(h, V::set(0.5));
  const D u_max = V::sub(w, one), v_max = V::sub(h, one);
  const I u_last = V::set_int(in.width > 2 ? in.width - 2 : 0), v_last = V::set_int(in.height > 2 ? in.height - 2 : 0);
  const int u_step = in.width > 1 ? 1 : 0;  // the right neighbour of the last column is itself
  const I stride = V::set_int(static_cast<int>(in.stride));
  const I v_step = V::set_int(in.height > 1 ? static_cast<int>(in.stride) : 0);
  const M below_reads = V::mask(in.below_reads), near_reads = V::mask(in.near_reads);
  const D near_x = V::set(in.near_x), behind = V::set(in.behind), out_value = V::set(in.out_value);
  const D below_value = V::set(in.below_value);

  // Two passes over blocks of points, projection then interpolation: each pass's chain of
  // dependent instructions is short enough for the CPU to overlap many iterations.
  constexpr std::size_t kBlock = 64;
  alignas(64) double u[kBlock], v[kBlock], fallback[kBlock];  // fallback: the score if not readable
  M readable[kBlock / L];
  const std::size_t done = count - count % L;
  for (std::size_t i = 0; i < done; i += kBlock) {
    const std::size_t n = done - i < kBlock ? done - i : kBlock;
    for (std::size_t j = 0; j < n; j += L) {
      D x, y;
      V::load_points(xy + 2 * (i + j), x, y);
      // The near-floor rule (NaN compares false, so NaN stays NaN).
      x = V::select(V::both(near_reads, V::both(V::ge(x, behind), V::lt(x, near_x))), near_x, x);

      D pu, pv;
      M front, in_fov;
      projector.project(x, y, pu, pv, front, in_fov);

      // Which policy applies: inside the image and the field of view, or below the image.
      const M columns = V::both(V::ge(pu, lo_edge), V::lt(pu, u_edge));
      const M rows = V::both(V::ge(pv, lo_edge), V::lt(pv, v_edge));
      const M inside = V::both(V::both(front, in_fov), V::both(columns, rows));
      const M under = V::both(front, V::ge(pv, v_edge));
      const M below = V::both(below_reads, under);
      // Non-finite points score 1, unreadable ones the policy's value (below or out of view).
      const M finite = V::both(V::lt(V::abs(x), infinity), V::lt(V::abs(y), infinity));
      V::store(u + j, pu);
      V::store(v + j, pv);
      V::store(fallback + j, V::select(finite, V::select(under, below_value, out_value), one));
      readable[j / L] = V::both(finite, V::either(inside, below));
    }

    for (std::size_t j = 0; j < n; j += L) {
      // Bilinear interpolation between pixel centres, constant beyond the outermost ones
      // (NaN-safe clamps: a non-finite point's score is decided below).
      const D pu = V::load(u + j), pv = V::load(v + j);
      const D uc = V::select(V::ge(pu, zero), V::select(V::le(pu, u_max), pu, u_max), zero);
      const D vc = V::select(V::ge(pv, zero), V::select(V::le(pv, v_max), pv, v_max), zero);
      const I u0 = V::min_int(V::truncate(uc), u_last), v0 = V::min_int(V::truncate(vc), v_last);
      const D a = V::sub(uc, V::to_double(u0)), b = V::sub(vc, V::to_double(v0));
      const I index = V::add_int(V::mul_int(v0, stride), u0);
      F s00, s10, s01, s11;
      V::gather_pairs(in.data, index, u_step, s00, s10);
      V::gather_pairs(in.data, V::add_int(index, v_step), u_step, s01, s11);
      // The differences of neighbouring pixels are taken in float, then widened.
      const D top = V::add(V::widen(s00), V::mul(a, V::widen(V::sub_float(s10, s00))));
      const D bottom = V::add(V::widen(s01), V::mul(a, V::widen(V::sub_float(s11, s01))));
      const D value = V::add(top, V::mul(b, V::sub(bottom, top)));
      V::storeu(scores + i + j, V::select(readable[j / L], value, V::load(fallback + j)));
    }
  }
  return done;
}

// Visibility of points [0, count - count % V::kLanes) as 1.0 / 0.0 (TsmScoreField::is_observed:
// finite, in front of the camera, inside its field of view and inside the image, through the
// same projection as score_lanes but of the point itself, not its near-floor stand-in); returns
// how many points that is.
template <class V>
std::size_t observed_lanes(const ScoreLookUp& in, const double* xy, std::size_t count, double* flags) {
  using D = typename V::D;
  using M = typename V::M;
  constexpr std::size_t L = V::kLanes;
  const LaneProjector<V> projector(in);
  const D one = V::set(1.0), zero = V::set(0.0), infinity = V::set(__builtin_huge_val());
  const D lo_edge = V::set(-0.5), u_edge = V::set(in.width - 0.5), v_edge = V::set(in.height - 0.5);
  const std::size_t done = count - count % L;
  for (std::size_t i = 0; i < done; i += L) {
    D x, y;
    V::load_points(xy + 2 * i, x, y);
    D pu, pv;
    M front, in_fov;
    projector.project(x, y, pu, pv, front, in_fov);
    const M columns = V::both(V::ge(pu, lo_edge), V::lt(pu, u_edge));
    const M rows = V::both(V::ge(pv, lo_edge), V::lt(pv, v_edge));
    const M finite = V::both(V::lt(V::abs(x), infinity), V::lt(V::abs(y), infinity));
    const M inside = V::both(V::both(finite, V::both(front, in_fov)), V::both(columns, rows));
    V::storeu(flags + i, V::select(inside, one, zero));
  }
  return done;
}

}  // namespace
}  // namespace saferpath::tsm
