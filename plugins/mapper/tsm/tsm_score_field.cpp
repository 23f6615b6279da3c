#include "tsm_score_field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace saferpath::tsm {

TsmScoreField::TsmScoreField(cv::Mat score, const CameraModel& camera, const ViewPolicy& policy,
                             std::string description)
    : score_(std::move(score)),
      camera_(camera),
      projector_(camera),
      policy_(policy),
      description_(std::move(description)) {
  if (score_.type() != CV_32FC1 || score_.empty())
    throw std::invalid_argument("tsm score field: the score image must be a non-empty CV_32FC1");
  if (score_.cols != camera_.width() || score_.rows != camera_.height())
    throw std::invalid_argument("tsm score field: camera size differs from the score image size");
  data_ = score_.ptr<float>(0);
  width_ = score_.cols;
  height_ = score_.rows;
  stride_ = score_.step1();
  // The nearest floor the camera sees: the farthest back-projection of the bottom row's pixel
  // centres (the bottom row is a curve on the floor with distortion; take its far end so that
  // every moved point lands inside the image).
  for (int u = 0; u < width_; ++u)
    if (const auto g = camera_.backproject({static_cast<double>(u), height_ - 1.0}))
      near_floor_x_ = std::max(near_floor_x_, g->x);
  near_floor_x_ += 1e-6;
  near_reads_ = policy_.below_view_reads_bottom_row && near_floor_x_ > 1e-6;
}

Point2 TsmScoreField::near_floor_query(Point2 p) const {
  // Between the robot (from the back of its footprint) and the nearest visible floor: the floor
  // at the same lateral offset, at
  // that nearest distance (the official code reads along the camera ray instead, which lands
  // far to the side for points beside the robot).
  if (policy_.below_view_reads_bottom_row && near_floor_x_ > 0.0 && p.x >= -policy_.near_floor_behind &&
      p.x < near_floor_x_)
    return {near_floor_x_, p.y};
  return p;
}

bool TsmScoreField::readable(const Pixel& p, bool in_field_of_view) const {
  if (in_field_of_view && p.u >= -0.5 && p.u < width_ - 0.5 && p.v >= -0.5 && p.v < height_ - 0.5) return true;
  // The floor between the robot and the bottom row, also beside it: the clamped bottom row
  // (which the TSM forces traversable), as the official code's clamping reads it.
  return policy_.below_view_reads_bottom_row && p.v >= height_ - 0.5;
}

double TsmScoreField::interpolate(double u, double v, double* ds_du, double* ds_dv) const {
  // Bilinear interpolation between pixel centres, constant beyond the outermost centres.
  const double uc = std::clamp(u, 0.0, width_ - 1.0), vc = std::clamp(v, 0.0, height_ - 1.0);
  const int u0 = std::min(static_cast<int>(uc), std::max(width_ - 2, 0));
  const int v0 = std::min(static_cast<int>(vc), std::max(height_ - 2, 0));
  const int u1 = std::min(u0 + 1, width_ - 1), v1 = std::min(v0 + 1, height_ - 1);
  const double a = uc - u0, b = vc - v0;
  const float* row0 = data_ + static_cast<std::size_t>(v0) * stride_;
  const float* row1 = data_ + static_cast<std::size_t>(v1) * stride_;
  const double s00 = row0[u0], s10 = row0[u1], s01 = row1[u0], s11 = row1[u1];
  const double top = s00 + a * (s10 - s00), bottom = s01 + a * (s11 - s01);
  if (ds_du) *ds_du = uc == u ? (1.0 - b) * (s10 - s00) + b * (s11 - s01) : 0.0;
  if (ds_dv) *ds_dv = vc == v ? bottom - top : 0.0;
  return top + b * (bottom - top);
}

double TsmScoreField::evaluate(Point2 query, Point2* gradient) const {
  if (gradient) *gradient = {0.0, 0.0};
  if (!is_finite(query)) return 1.0;
  const Point2 point = near_floor_query(query);
  const bool moved = point.x != query.x;
  const GroundProjection p = camera_.project_ground_with_jacobian(point);
  if (!p.in_front || !readable(p.pixel, p.in_field_of_view)) return policy_.out_of_view_value;
  double ds_du = 0.0, ds_dv = 0.0;
  const double value = interpolate(p.pixel.u, p.pixel.v, gradient ? &ds_du : nullptr, gradient ? &ds_dv : nullptr);
  if (gradient)  // a moved point's score does not change with its x
    *gradient = {moved ? 0.0 : ds_du * p.du_dx + ds_dv * p.dv_dx, ds_du * p.du_dy + ds_dv * p.dv_dy};
  return value;
}

namespace {

// What the batch look-up reads: the score image, the image bounds and the policy.
struct LookUp {
  const float* data;
  std::size_t stride;  // floats per row
  int width, height;
  bool below_reads;
  double out_value;
};

// The portable batch look-up: project a block without branches, then interpolate it.
void score_scalar(const LookUp& L, const GroundProjector& projector, const Point2* points, std::size_t count,
                  double* scores) {
  constexpr std::size_t kBlock = 64;
  double u[kBlock], v[kBlock];
  unsigned char result[kBlock];
  const double w = L.width, h = L.height;
  const double u_max = w - 1.0, v_max = h - 1.0;
  const int u_last = std::max(L.width - 2, 0), v_last = std::max(L.height - 2, 0);
  const int u_step = L.width > 1 ? 1 : 0;
  const std::size_t v_step = L.height > 1 ? L.stride : 0;
  for (std::size_t start = 0; start < count; start += kBlock) {
    const std::size_t n = std::min(kBlock, count - start);
    const Point2* p = points + start;
    projector.project_batch(p, n, u, v, result);
    for (std::size_t i = 0; i < n; ++i) {
      const bool finite = std::isfinite(p[i].x) && std::isfinite(p[i].y);
      const double pu = u[i], pv = v[i];
      const bool columns = pu >= -0.5 && pu < w - 0.5;
      const bool inside = result[i] == 2 && columns && pv >= -0.5 && pv < h - 0.5;
      const bool below = L.below_reads && result[i] != 0 && pv >= h - 0.5;
      // NaN-safe clamps (a non-finite point gives NaN pixels; its score is decided below).
      const double uc = pu >= 0.0 ? (pu <= u_max ? pu : u_max) : 0.0;
      const double vc = pv >= 0.0 ? (pv <= v_max ? pv : v_max) : 0.0;
      const int u0 = std::min(static_cast<int>(uc), u_last), v0 = std::min(static_cast<int>(vc), v_last);
      const double a = uc - u0, b = vc - v0;
      const float* r0 = L.data + static_cast<std::size_t>(v0) * L.stride + u0;
      const float* r1 = r0 + v_step;
      // The differences of neighbouring pixels are taken in float, then widened.
      const double top = r0[0] + a * (r0[u_step] - r0[0]);
      const double bottom = r1[0] + a * (r1[u_step] - r1[0]);
      const double value = top + b * (bottom - top);
      scores[i + start] = !finite ? 1.0 : (inside || below) ? value : L.out_value;
    }
  }
}

#if defined(__x86_64__) || defined(__i386__)
#define SAFERPATH_TSM_AVX2 1
// score_scalar() four points at a time with AVX2: the same IEEE operations in the same order
// (no FMA, which would round differently), so the scores are bit-identical to the portable
// path. Needs width >= 2 (then u_step = 1 and a pixel's right neighbour is the next float).
// Handles count - count % 4 points and returns how many it did.
__attribute__((target("avx2"))) std::size_t score_avx2(const LookUp& L, const GroundProjector& projector,
                                                       const Point2* points, std::size_t count, double* scores) {
  const GroundProjector::Coefficients c = projector.coefficients();
  const __m256d a0 = _mm256_set1_pd(c.a[0]), a1 = _mm256_set1_pd(c.a[1]), a2 = _mm256_set1_pd(c.a[2]);
  const __m256d a3 = _mm256_set1_pd(c.a[3]), a4 = _mm256_set1_pd(c.a[4]), a5 = _mm256_set1_pd(c.a[5]);
  const __m256d a6 = _mm256_set1_pd(c.a[6]), a7 = _mm256_set1_pd(c.a[7]), a8 = _mm256_set1_pd(c.a[8]);
  const __m256d k1 = _mm256_set1_pd(c.k1), k2 = _mm256_set1_pd(c.k2), k3 = _mm256_set1_pd(c.k3);
  const __m256d p1 = _mm256_set1_pd(c.p1), p2 = _mm256_set1_pd(c.p2);
  const __m256d fx = _mm256_set1_pd(c.fx), fy = _mm256_set1_pd(c.fy), cx = _mm256_set1_pd(c.cx),
                cy = _mm256_set1_pd(c.cy), fov = _mm256_set1_pd(c.fov_r2);
  const __m256d one = _mm256_set1_pd(1.0), two = _mm256_set1_pd(2.0), zero = _mm256_setzero_pd();
  const __m256d min_depth = _mm256_set1_pd(1e-6), infinity = _mm256_set1_pd(HUGE_VAL);
  const __m256d abs_mask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
  const __m256d w = _mm256_set1_pd(L.width), h = _mm256_set1_pd(L.height);
  const __m256d lo_edge = _mm256_set1_pd(-0.5), u_edge = _mm256_sub_pd(w, _mm256_set1_pd(0.5)),
                v_edge = _mm256_sub_pd(h, _mm256_set1_pd(0.5));
  const __m256d u_max = _mm256_sub_pd(w, one), v_max = _mm256_sub_pd(h, one);
  const __m128i u_last = _mm_set1_epi32(std::max(L.width - 2, 0)), v_last = _mm_set1_epi32(std::max(L.height - 2, 0));
  const __m128i stride = _mm_set1_epi32(static_cast<int>(L.stride));
  const __m128i v_step = _mm_set1_epi32(L.height > 1 ? static_cast<int>(L.stride) : 0);
  const __m256d below_reads = L.below_reads ? _mm256_castsi256_pd(_mm256_set1_epi64x(-1)) : zero;
  const __m256d out_value = _mm256_set1_pd(L.out_value);
  // Splits 4 pairs (left, right) of floats into the 4 left ones (low half) and the right ones.
  const __m256i split = _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7);
  const long long* pairs = reinterpret_cast<const long long*>(L.data);  // gathered as 8-byte pairs

  // Two passes over blocks of points, projection then interpolation: each pass's chain of
  // dependent instructions is short enough for the CPU to overlap many iterations.
  constexpr std::size_t kBlock = 64;
  alignas(32) double u[kBlock], v[kBlock], finite[kBlock], readable[kBlock];  // masks as all-ones doubles
  const std::size_t done = count - count % 4;
  for (std::size_t i = 0; i < done; i += kBlock) {
    const std::size_t n = std::min(kBlock, done - i);
    for (std::size_t j = 0; j < n; j += 4) {
      // x = (x0, x1, x2, x3), y likewise, from the interleaved points.
      const __m256d p01 = _mm256_loadu_pd(&points[i + j].x), p23 = _mm256_loadu_pd(&points[i + j + 2].x);
      const __m256d x = _mm256_permute4x64_pd(_mm256_unpacklo_pd(p01, p23), 0xD8);
      const __m256d y = _mm256_permute4x64_pd(_mm256_unpackhi_pd(p01, p23), 0xD8);

      // GroundProjector::project_batch().
      const __m256d X = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(a0, x), _mm256_mul_pd(a1, y)), a2);
      const __m256d Y = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(a3, x), _mm256_mul_pd(a4, y)), a5);
      const __m256d Z = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(a6, x), _mm256_mul_pd(a7, y)), a8);
      const __m256d front = _mm256_cmp_pd(Z, min_depth, _CMP_GT_OQ);
      const __m256d inv = _mm256_div_pd(one, _mm256_blendv_pd(one, Z, front));
      const __m256d xn = _mm256_mul_pd(X, inv), yn = _mm256_mul_pd(Y, inv);
      const __m256d r2 = _mm256_add_pd(_mm256_mul_pd(xn, xn), _mm256_mul_pd(yn, yn));
      const __m256d radial = _mm256_add_pd(
          one, _mm256_mul_pd(r2, _mm256_add_pd(k1, _mm256_mul_pd(r2, _mm256_add_pd(k2, _mm256_mul_pd(r2, k3))))));
      const __m256d xnyn2p1 = _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(two, p1), xn), yn);
      const __m256d xnyn2p2 = _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(two, p2), xn), yn);
      const __m256d xd = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(xn, radial), xnyn2p1),
                                       _mm256_mul_pd(p2, _mm256_add_pd(r2, _mm256_mul_pd(_mm256_mul_pd(two, xn), xn))));
      const __m256d yd =
          _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(yn, radial),
                                      _mm256_mul_pd(p1, _mm256_add_pd(r2, _mm256_mul_pd(_mm256_mul_pd(two, yn), yn)))),
                        xnyn2p2);
      const __m256d pu = _mm256_add_pd(_mm256_mul_pd(fx, xd), cx);
      const __m256d pv = _mm256_add_pd(_mm256_mul_pd(fy, yd), cy);

      // Which policy applies.
      const __m256d finite_now = _mm256_and_pd(_mm256_cmp_pd(_mm256_and_pd(x, abs_mask), infinity, _CMP_LT_OQ),
                                               _mm256_cmp_pd(_mm256_and_pd(y, abs_mask), infinity, _CMP_LT_OQ));
      const __m256d columns =
          _mm256_and_pd(_mm256_cmp_pd(pu, lo_edge, _CMP_GE_OQ), _mm256_cmp_pd(pu, u_edge, _CMP_LT_OQ));
      const __m256d rows = _mm256_and_pd(_mm256_cmp_pd(pv, lo_edge, _CMP_GE_OQ), _mm256_cmp_pd(pv, v_edge, _CMP_LT_OQ));
      const __m256d inside =
          _mm256_and_pd(_mm256_and_pd(front, _mm256_cmp_pd(r2, fov, _CMP_LE_OQ)), _mm256_and_pd(columns, rows));
      const __m256d below = _mm256_and_pd(below_reads, _mm256_and_pd(front, _mm256_cmp_pd(pv, v_edge, _CMP_GE_OQ)));
      _mm256_store_pd(u + j, pu);
      _mm256_store_pd(v + j, pv);
      _mm256_store_pd(finite + j, finite_now);
      _mm256_store_pd(readable + j, _mm256_or_pd(inside, below));
    }

    for (std::size_t j = 0; j < n; j += 4) {
      // Bilinear interpolation with NaN-safe clamps.
      const __m256d pu = _mm256_load_pd(u + j), pv = _mm256_load_pd(v + j);
      const __m256d uc = _mm256_blendv_pd(zero, _mm256_blendv_pd(u_max, pu, _mm256_cmp_pd(pu, u_max, _CMP_LE_OQ)),
                                          _mm256_cmp_pd(pu, zero, _CMP_GE_OQ));
      const __m256d vc = _mm256_blendv_pd(zero, _mm256_blendv_pd(v_max, pv, _mm256_cmp_pd(pv, v_max, _CMP_LE_OQ)),
                                          _mm256_cmp_pd(pv, zero, _CMP_GE_OQ));
      const __m128i u0 = _mm_min_epi32(_mm256_cvttpd_epi32(uc), u_last);
      const __m128i v0 = _mm_min_epi32(_mm256_cvttpd_epi32(vc), v_last);
      const __m256d a = _mm256_sub_pd(uc, _mm256_cvtepi32_pd(u0)), b = _mm256_sub_pd(vc, _mm256_cvtepi32_pd(v0));
      const __m128i index = _mm_add_epi32(_mm_mullo_epi32(v0, stride), u0);
      const __m256 top_pairs =
          _mm256_permutevar8x32_ps(_mm256_castsi256_ps(_mm256_i32gather_epi64(pairs, index, 4)), split);
      const __m256 bottom_pairs = _mm256_permutevar8x32_ps(
          _mm256_castsi256_ps(_mm256_i32gather_epi64(pairs, _mm_add_epi32(index, v_step), 4)), split);
      const __m128 s00 = _mm256_castps256_ps128(top_pairs), s10 = _mm256_extractf128_ps(top_pairs, 1);
      const __m128 s01 = _mm256_castps256_ps128(bottom_pairs), s11 = _mm256_extractf128_ps(bottom_pairs, 1);
      const __m256d top = _mm256_add_pd(_mm256_cvtps_pd(s00), _mm256_mul_pd(a, _mm256_cvtps_pd(_mm_sub_ps(s10, s00))));
      const __m256d bottom =
          _mm256_add_pd(_mm256_cvtps_pd(s01), _mm256_mul_pd(a, _mm256_cvtps_pd(_mm_sub_ps(s11, s01))));
      const __m256d value = _mm256_add_pd(top, _mm256_mul_pd(b, _mm256_sub_pd(bottom, top)));

      // Non-finite points score 1, unreadable ones the policy's value.
      const __m256d selected = _mm256_blendv_pd(out_value, value, _mm256_load_pd(readable + j));
      _mm256_storeu_pd(scores + i + j, _mm256_blendv_pd(one, selected, _mm256_load_pd(finite + j)));
    }
  }
  return done;
}
#endif

}  // namespace

void TsmScoreField::score(const Point2* points, std::size_t count, double* scores) const {
  // The hot path of every refiner, without branches. Same values as evaluate(point, nullptr).
  const LookUp look_up{data_, stride_, width_, height_, policy_.below_view_reads_bottom_row, policy_.out_of_view_value};
#ifdef SAFERPATH_TSM_AVX2
  static const bool avx2 = __builtin_cpu_supports("avx2");
#endif
  // In chunks: near-floor points are moved first (see near_floor_query), then looked up.
  constexpr std::size_t kChunk = 256;
  const double behind = -policy_.near_floor_behind;
  Point2 moved[kChunk];
  for (std::size_t start = 0; start < count; start += kChunk) {
    const std::size_t n = std::min(kChunk, count - start);
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 p = points[start + i];
      // Branchless form of near_floor_query() (NaN compares false, so NaN stays NaN).
      const bool near = near_reads_ && p.x >= behind && p.x < near_floor_x_;
      moved[i] = {near ? near_floor_x_ : p.x, p.y};
    }
    std::size_t done = 0;
#ifdef SAFERPATH_TSM_AVX2
    if (avx2 && width_ >= 2 && n >= 4) done = score_avx2(look_up, projector_, moved, n, scores + start);
#endif
    if (done < n) score_scalar(look_up, projector_, moved + done, n - done, scores + start + done);
  }
}

void TsmScoreField::score_with_gradient(const Point2* points, std::size_t count, double* scores,
                                        Point2* gradients) const {
  for (std::size_t i = 0; i < count; ++i) scores[i] = evaluate(points[i], &gradients[i]);
}

bool TsmScoreField::is_observed(Point2 point) const {
  if (!is_finite(point)) return false;
  const GroundProjection p = camera_.project_ground_with_jacobian(point);
  return p.in_front && p.in_field_of_view && p.in_image;
}

}  // namespace saferpath::tsm
