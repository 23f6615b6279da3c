#pragma once
// Lane operations: the vocabulary in which code that runs on 1, 4 or 8 doubles at once is
// written once, as a template over a lanes class V (OneLane here; Avx2Lanes, Avx512Lanes in
// lanes_avx2.h / lanes_avx512.h):
//
//   V::kLanes                        lanes per vector (1, 4, 8)
//   V::D, V::M, V::I, V::F            doubles, lane mask, int32s, floats (kLanes of each)
//   set(x), load(p), store(p, a)     broadcast; aligned (alignas(64)) load and store
//   loadu(p), storeu(p, a)           unaligned load and store
//   load_points(xy, x, y)            de-interleave kLanes (x, y) pairs; store_points() back
//   add sub mul div sqrt abs neg     IEEE double arithmetic, correctly rounded, lane by lane
//   copysign(mag, sign)              |mag| with the sign bit of sign
//   lt le ge gt eq                   ordered comparisons (false when either side is NaN)
//   sign_mask(a)                     lanes whose sign bit is set (-0.0 included)
//   both either mask(bool)           mask logic
//   select(m, yes, no)               yes where m, else no
//   truncate(a) to_double(i) set_int add_int mul_int min_int    int32 lanes
//   gather_pairs(base, index, step, left, right)   floats base[index], base[index + step]
//                                                  (the vector versions need step == 1)
//   sub_float(a, b) widen(f)         float subtraction; float -> double
//
// Every version evaluates exactly the IEEE operation it is asked for (no fused multiply-add:
// the vector translation units are compiled with -ffp-contract=off), so a template gives bit
// for bit the same results in every version. The structs live in an unnamed namespace: each
// translation unit, compiled for its own instruction set, gets a private copy, and nothing
// built for a wider instruction set can be linked into code that runs on any CPU. For the same
// reason those translation units include only these headers and plain-data headers, and call
// no inline function of any other header.

#include <cstddef>

namespace saferpath::simd {
namespace {  // NOLINT: a private copy per translation unit, on purpose (see above)

struct OneLane {
  static constexpr std::size_t kLanes = 1;
  using D = double;
  using M = bool;
  using I = int;
  using F = float;
  static D set(double x) { return x; }
  static D load(const double* p) { return *p; }
  static D loadu(const double* p) { return *p; }
  static void store(double* p, D x) { *p = x; }
  static void storeu(double* p, D x) { *p = x; }
  static void load_points(const double* xy, D& x, D& y) {
    x = xy[0];
    y = xy[1];
  }
  static void store_points(double* xy, D x, D y) {
    xy[0] = x;
    xy[1] = y;
  }
  static D add(D a, D b) { return a + b; }
  static D sub(D a, D b) { return a - b; }
  static D mul(D a, D b) { return a * b; }
  static D div(D a, D b) { return a / b; }
  static D sqrt(D a) { return __builtin_sqrt(a); }
  static D abs(D a) { return __builtin_fabs(a); }
  static D neg(D a) { return -a; }
  static D copysign(D mag, D sign) { return __builtin_copysign(mag, sign); }
  static M lt(D a, D b) { return a < b; }
  static M le(D a, D b) { return a <= b; }
  static M ge(D a, D b) { return a >= b; }
  static M gt(D a, D b) { return a > b; }
  static M eq(D a, D b) { return a == b; }
  static M sign_mask(D a) { return __builtin_signbit(a) != 0; }
  static M both(M a, M b) { return a && b; }
  static M either(M a, M b) { return a || b; }
  static M mask(bool on) { return on; }
  static D select(M m, D yes, D no) { return m ? yes : no; }
  static I truncate(D a) { return static_cast<int>(a); }  // callers clamp a into int range first
  static D to_double(I a) { return a; }
  static I set_int(int a) { return a; }
  static I add_int(I a, I b) { return a + b; }
  static I mul_int(I a, I b) { return a * b; }
  static I min_int(I a, I b) { return a < b ? a : b; }
  static void gather_pairs(const float* base, I index, int step, F& left, F& right) {
    left = base[index];
    right = base[index + step];
  }
  static F sub_float(F a, F b) { return a - b; }
  static D widen(F a) { return a; }
};

}  // namespace
}  // namespace saferpath::simd
