// The batch look-up with AVX2, four points at a time. Compiled with -mavx2 -ffp-contract=off
// (no FMA: the products and sums round exactly as in the portable version).
#include <immintrin.h>

#include "score_lookup_lanes.h"

namespace saferpath::tsm {
namespace {

struct Avx2 {
  static constexpr std::size_t kLanes = 4;
  using D = __m256d;
  using M = __m256d;  // all-ones or all-zeros lanes
  using I = __m128i;
  using F = __m128;
  static D set(double x) { return _mm256_set1_pd(x); }
  static D load(const double* p) { return _mm256_load_pd(p); }
  static void store(double* p, D x) { _mm256_store_pd(p, x); }
  static void store_unaligned(double* p, D x) { _mm256_storeu_pd(p, x); }
  // x = (x0, x1, x2, x3), y likewise, from four interleaved points.
  static void load_points(const double* xy, D& x, D& y) {
    const __m256d p01 = _mm256_loadu_pd(xy), p23 = _mm256_loadu_pd(xy + 4);
    x = _mm256_permute4x64_pd(_mm256_unpacklo_pd(p01, p23), 0xD8);
    y = _mm256_permute4x64_pd(_mm256_unpackhi_pd(p01, p23), 0xD8);
  }
  static D add(D a, D b) { return _mm256_add_pd(a, b); }
  static D sub(D a, D b) { return _mm256_sub_pd(a, b); }
  static D mul(D a, D b) { return _mm256_mul_pd(a, b); }
  static D div(D a, D b) { return _mm256_div_pd(a, b); }
  static D abs(D a) { return _mm256_and_pd(a, _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL))); }
  static M lt(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
  static M le(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
  static M ge(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_GE_OQ); }
  static M gt(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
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
  // The float pairs (p[i], p[i + 1]) at the four indices, as a gather of 8-byte pairs split
  // into the left and the right floats (step is 1: the width is at least 2).
  static void gather_pairs(const float* base, I index, int /*step*/, F& left, F& right) {
    const __m256i pairs = _mm256_i32gather_epi64(reinterpret_cast<const long long*>(base), index, 4);
    const __m256 split = _mm256_permutevar8x32_ps(_mm256_castsi256_ps(pairs), _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7));
    left = _mm256_castps256_ps128(split);
    right = _mm256_extractf128_ps(split, 1);
  }
  static F sub_float(F a, F b) { return _mm_sub_ps(a, b); }
  static D widen(F a) { return _mm256_cvtps_pd(a); }
};

}  // namespace

std::size_t score_avx2(const ScoreLookUp& look_up, const double* xy, std::size_t count, double* scores) {
  if (look_up.width < 2) return 0;
  return score_lanes<Avx2>(look_up, xy, count, scores);
}

}  // namespace saferpath::tsm
