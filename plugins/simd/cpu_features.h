#pragma once
// Which vector instruction sets this CPU (and its operating system) supports, for code that
// has a version per instruction set (lanes_*.h).

namespace saferpath::simd {

// AVX2 (4 double lanes). False on other architectures.
bool cpu_has_avx2();
// AVX-512 Foundation (8 double lanes), with the OS saving its registers. False elsewhere.
bool cpu_has_avx512f();

}  // namespace saferpath::simd
