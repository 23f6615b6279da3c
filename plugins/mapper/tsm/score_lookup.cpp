#include "score_lookup.h"

#include <cmath>

#include "score_lookup_lanes.h"

namespace saferpath::tsm {
namespace {

// One lane: plain doubles, bool masks.
struct OneLane {
  static constexpr std::size_t kLanes = 1;
  using D = double;
  using M = bool;
  using I = int;
  using F = float;
  static D set(double x) { return x; }
  static D load(const double* p) { return *p; }
  static void store(double* p, D x) { *p = x; }
  static void store_unaligned(double* p, D x) { *p = x; }
  static void load_points(const double* xy, D& x, D& y) {
    x = xy[0];
    y = xy[1];
  }
  static D add(D a, D b) { return a + b; }
  static D sub(D a, D b) { return a - b; }
  static D mul(D a, D b) { return a * b; }
  static D div(D a, D b) { return a / b; }
  static D abs(D a) { return std::fabs(a); }
  static M lt(D a, D b) { return a < b; }
  static M le(D a, D b) { return a <= b; }
  static M ge(D a, D b) { return a >= b; }
  static M gt(D a, D b) { return a > b; }
  static M both(M a, M b) { return a && b; }
  static M either(M a, M b) { return a || b; }
  static M mask(bool on) { return on; }
  static D select(M m, D yes, D no) { return m ? yes : no; }
  static I truncate(D a) { return static_cast<int>(a); }  // a is clamped to the image: no overflow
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

void score_portable(const ScoreLookUp& look_up, const double* xy, std::size_t count, double* scores) {
  score_lanes<OneLane>(look_up, xy, count, scores);
}

#if defined(__x86_64__) || defined(__i386__)
bool avx2_available() {
  static const bool available = __builtin_cpu_supports("avx2");
  return available;
}

bool avx512_available() {
  static const bool available = __builtin_cpu_supports("avx512f");
  return available;
}
#endif

}  // namespace saferpath::tsm
