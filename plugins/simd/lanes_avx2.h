#pragma once
// The lane operations of lanes_one.h with AVX2: four doubles per vector. Include only in a
// translation unit compiled with -mavx2 -ffp-contract=off (saferpath_add_lane_sources).

#include <cstddef>

#include <immintrin.h>

#ifndef __AVX2__
#error "lanes_avx2.h needs -mavx2 (saferpath_add_lane_sources)"
#endif

namespace saferpath::simd {
namespace {  // NOLINT: a private copy per translation unit, on purpose (lanes_one.h)

struct Avx2Lanes {
  static constexpr std::size_t kLanes = 4;
  using D = __m256d;
  using M = __m256d;  // all-ones or all-zeros lanes
  using I = __m128i;
  using F = __m128;
  static D set(double x) { return _mm256_set1_pd(x); }
  static D load(const double* p) { return _mm256_load_pd(p); }
  static D loadu(const double* p) { return _mm256_loadu_pd(p); }
  static void store(double* p, D x) { _mm256_store_pd(p, x); }
  static void storeu(double* p, D x) { _mm256_storeu_pd(p, x); }
  // x = (x0, x1, x2, x3), y likewise, from four interleaved points, and back.
  static void load_points(const double* xy, D& x, D& y) {
    const __m256d p01 = _mm256_loadu_pd(xy), p23 = _mm256_loadu_pd(xy + 4);
    x = _mm256_permute4x64_pd(_mm256_unpacklo_pd(p01, p23), 0xD8);
    y = _mm256_permute4x64_pd(_mm256_unpackhi_pd(p01, p23), 0xD8);
  }
  static void store_points(double* xy, D x, D y) {
    const __m256d lo = _mm256_unpacklo_pd(x, y), hi = _mm256_unpackhi_pd(x, y);  // (x0 y0 x2 y2), (x1 y1 x3 y3)
    _mm256_storeu_pd(xy, _mm256_permute2f128_pd(lo, hi, 0x20));
    _mm256_storeu_pd(xy + 4, _mm256_permute2f128_pd(lo, hi, 0x31));
  }
  static D add(D a, D b) { return _mm256_add_pd(a, b); }
  static D sub(D a, D b) { return _mm256_sub_pd(a, b); }
  static D mul(D a, D b) { return _mm256_mul_pd(a, b); }
  static D div(D a, D b) { return _mm256_div_pd(a, b); }
  static D sqrt(D a) { return _mm256_sqrt_pd(a); }
  static D abs(D a) { return _mm256_and_pd(a, _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL))); }
  static D neg(D a) { return _mm256_xor_pd(a, _mm256_set1_pd(-0.0)); }
  static D copysign(D mag, D sign) {
    const __m256d bit = _mm256_set1_pd(-0.0);
    return _mm256_or_pd(_mm256_andnot_pd(bit, mag), _mm256_and_pd(bit, sign));
  }
  static M lt(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
  static M le(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
  static M ge(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_GE_OQ); }
  static M gt(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
  static M eq(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_EQ_OQ); }
  static M sign_mask(D a) { return _mm256_castsi256_pd(_mm256_cmpgt_epi64(_mm256_setzero_si256(), _mm256_castpd_si256(a))); }
  static M both(M a, M b) { return _mm256_and_pd(a, b); }
  static M either(M a, M b) { return _mm256_or_pd(a, b); }
  static M mask(bool on) { return on ? _mm256_castsi256_pd(_mm256_set1_epi64x(-1)) : _mm256_setzero_pd(); }
  static D select(M m, D yes, D no) { return _mm256_blendv_pd(no, yes, m); }
  static I truncate(D a) { return _mm256_cvttpd_epi32(a); }
  static D to_double(I a) { return _mm256_cvtepi32_pd(a); }
  static I set_int(int a) { return _mm_set1_epi32(a); }
  static I add_int(I a, I b) { return _mm_add_epi32(a, b); }
  static I mul_int(I a, I b) { return _mm_mullo_epi32(a, b); }
  static I min_int(I a, I b) { return _mm_min_epi32(a, b); }
  // A gather of the 8-byte pairs at the four indices, split into left and right floats.
  static void gather_pairs(const float* base, I index, int /*step == 1*/, F& left, F& right) {
    const __m256i pairs = _mm256_i32gather_epi64(reinterpret_cast<const long long*>(base), index, 4);
    const __m256 split = _mm256_permutevar8x32_ps(_mm256_castsi256_ps(pairs), _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7));
    left = _mm256_castps256_ps128(split);
    right = _mm256_extractf128_ps(split, 1);
  }
  static F sub_float(F a, F b) { return _mm_sub_ps(a, b); }
  static D widen(F a) { return _mm256_cvtps_pd(a); }
};

}  // namespace
}  // namespace saferpath::simd
