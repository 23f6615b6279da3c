#pragma once
// The batch fusion of the `octomap` field (OctomapScoreField::score) — robot-frame point ->
// memory grid cell -> bilinear remembered score, fused with the current frame's score and
// visibility — as plain data and one function per instruction set, like the TSM's look-up
// (plugins/mapper/tsm/score_lookup.h). Every version gives bit for bit the values of the
// field's per-point fuse() (the same IEEE operations in the same order, no FMA).

#include <cstddef>

namespace saferpath::octomap_memory {

// Everything the fusion reads. Plain data, so that the per-ISA translation units need no other
// header.
struct FusedLookUp {
  const float* score = nullptr;  // the memory's score grid, CV_32FC1 rows of `stride` floats
  const float* known = nullptr;  // 1 where the column was observed, else 0; same layout, plus one
                                 // float of padding at the end (the vector gathers read pairs)
  std::size_t stride = 0;
  int cols = 0, rows = 0;
  double capture_x = 0, capture_y = 0, cos = 1, sin = 0;  // robot frame at capture -> odometry
  double origin_x = 0, origin_y = 0, resolution = 1;      // odometry -> cell coordinates (divided, as memory_score)
  bool in_view_max = true;                                // in view: max(current, memory) where known (else current)
  bool unobserved_current = true;                         // never observed: the current score (else unobserved_value)
  double unobserved_value = 1.0;
};

// Fused scores of `count` points (interleaved x, y doubles) given the current field's scores
// and visibility (1.0 observed, 0.0 not) of the same points. The portable version does all.
void fuse_portable(const FusedLookUp& look_up, const double* xy, std::size_t count, const double* current,
                   const double* in_view, double* scores);

// Vectorised versions: the first count - count % lanes points; they return how many (0 when the
// grid has fewer than 2 columns). Call only when the CPU has the instruction set; x86-64 only.
std::size_t fuse_avx2(const FusedLookUp& look_up, const double* xy, std::size_t count, const double* current,
                      const double* in_view, double* scores);
std::size_t fuse_avx512(const FusedLookUp& look_up, const double* xy, std::size_t count, const double* current,
                        const double* in_view, double* scores);

}  // namespace saferpath::octomap_memory
