#pragma once
// The lane operations of lanes_one.h with AVX-512F: eight doubles per vector. Include only in a
// translation unit compiled with -mavx512f -ffp-contract=off (saferpath_add_lane_sources).

#include <cstddef>

#include <immintrin.h>

#ifndef __AVX512F__
#error "lanes_avx512.h needs -mavx512f (saferpath_add_lane_sources)"
#endif

namespace saferpath::simd {
namespace {  // NOLINT: a private copy per translation unit, on purpose (lanes_one.h)

struct Avx512Lanes {
  static constexpr std::size_t kLanes = 8;
  using D = __m512d;
  using M = __mmask8;
  using I = __m256i;
  using F = __m256;
  static D set(double x) { return _mm512_set1_pd(x); }
  static D load(const double* p) { return _mm512_load_pd(p); }
  static D loadu(const double* p) { return _mm512_loadu_pd(p); }
  static void store(double* p, D x) { _mm512_store_pd(p, x); }
  static void storeu(double* p, D x) { _mm512_storeu_pd(p, x); }
  // The even doubles of 8 interleaved points are x, the odd ones y; and back.
  static void load_points(const double* xy, D& x, D& y) {
    const __m512d lo = _mm512_loadu_pd(xy), hi = _mm512_loadu_pd(xy + 8);
    x = _mm512_permutex2var_pd(lo, _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14), hi);
    y = _mm512_permutex2var_pd(lo, _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15), hi);
  }
  static void store_points(double* xy, D x, D y) {
    _mm512_storeu_pd(xy, _mm512_permutex2var_pd(x, _mm512_setr_epi64(0, 8, 1, 9, 2, 10, 3, 11), y));
    _mm512_storeu_pd(xy + 8, _mm512_permutex2var_pd(x, _mm512_setr_epi64(4, 12, 5, 13, 6, 14, 7, 15), y));
  }
  static D add(D a, D b) { return _mm512_add_pd(a, b); }
  static D sub(D a, D b) { return _mm512_sub_pd(a, b); }
  static D mul(D a, D b) { return _mm512_mul_pd(a, b); }
  static D div(D a, D b) { return _mm512_div_pd(a, b); }
  static D sqrt(D a) { return _mm512_sqrt_pd(a); }
  static D abs(D a) { return _mm512_abs_pd(a); }
  static D neg(D a) {
    return _mm512_castsi512_pd(_mm512_xor_si512(_mm512_castpd_si512(a), _mm512_set1_epi64(static_cast<long long>(1ULL << 63))));
  }
  static D copysign(D mag, D sign) {
    const __m512i bit = _mm512_set1_epi64(static_cast<long long>(1ULL << 63));
    return _mm512_castsi512_pd(_mm512_or_si512(_mm512_andnot_si512(bit, _mm512_castpd_si512(mag)),
                                               _mm512_and_si512(bit, _mm512_castpd_si512(sign))));
  }
  static M lt(D a, D b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
  static M le(D a, D b) { return _mm512_cmp_pd_mask(a, b, _CMP_LE_OQ); }
  static M ge(D a, D b) { return _mm512_cmp_pd_mask(a, b, _CMP_GE_OQ); }
  static M gt(D a, D b) { return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ); }
  static M eq(D a, D b) { return _mm512_cmp_pd_mask(a, b, _CMP_EQ_OQ); }
  static M sign_mask(D a) { return _mm512_cmplt_epi64_mask(_mm512_castpd_si512(a), _mm512_setzero_si512()); }
  static M both(M a, M b) { return static_cast<M>(a & b); }
  static M either(M a, M b) { return static_cast<M>(a | b); }
  static M mask(bool on) { return on ? static_cast<M>(0xFF) : static_cast<M>(0); }
  static D select(M m, D yes, D no) { return _mm512_mask_blend_pd(m, no, yes); }
  static I truncate(D a) { return _mm512_cvttpd_epi32(a); }
  static D to_double(I a) { return _mm512_cvtepi32_pd(a); }
  static I set_int(int a) { return _mm256_set1_epi32(a); }
  static I add_int(I a, I b) { return _mm256_add_epi32(a, b); }
  static I mul_int(I a, I b) { return _mm256_mullo_epi32(a, b); }
  static I min_int(I a, I b) { return _mm256_min_epi32(a, b); }
  // A gather of the 8-byte pairs at the eight indices: low halves left, high halves right.
  static void gather_pairs(const float* base, I index, int /*step == 1*/, F& left, F& right) {
    const __m512i pairs = _mm512_i32gather_epi64(index, base, 4);
    left = _mm256_castsi256_ps(_mm512_cvtepi64_epi32(pairs));
    right = _mm256_castsi256_ps(_mm512_cvtepi64_epi32(_mm512_srli_epi64(pairs, 32)));
  }
  static F sub_float(F a, F b) { return _mm256_sub_ps(a, b); }
  static D widen(F a) { return _mm512_cvtps_pd(a); }
};

}  // namespace
}  // namespace saferpath::simd
