#include "cpu_features.h"

namespace saferpath::simd {

#if defined(__x86_64__) || defined(__i386__)
bool cpu_has_avx2() {
  static const bool available = __builtin_cpu_supports("avx2");
  return available;
}

bool cpu_has_avx512f() {
  static const bool available = __builtin_cpu_supports("avx512f");
  return available;
}
#else
bool cpu_has_avx2() { return false; }
bool cpu_has_avx512f() { return false; }
#endif

}  // namespace saferpath::simd
