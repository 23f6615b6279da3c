#pragma once
// The batch score look-up of a TSM field — ground point -> pixel -> bilinear score — as plain
// data and one function per instruction set. TsmScoreField::score() picks the widest the CPU
// has; every version gives bit for bit the scores of the portable one (the same IEEE
// operations in the same order, no FMA), so results do not depend on the machine.

#include <cstddef>

#include "saferpath/lens_model.h"

namespace saferpath::tsm {

// Everything a look-up reads. Plain data (no functions), so that the per-ISA translation units
// need no other header than lens_model.h (plain data and templates).
struct ScoreLookUp {
  const float* data = nullptr;  // the score image, CV_32FC1
  std::size_t stride = 0;       // floats per row
  int width = 0, height = 0;
  // View policy.
  bool below_reads = true;   // points below the image read the clamped bottom row
  double out_value = 1.0;    // score of points without image data (beside, above, behind)
  double below_value = 1.0;  // score of points below the image when they do not read the bottom row
  // Near-floor rule (TsmScoreField::near_floor_query): x in [behind, near_x) reads x = near_x.
  bool near_reads = false;
  double near_x = 0.0, behind = 0.0;
  // The camera's ground projection (GroundProjector::coefficients()).
  GroundProjectionCoefficients projection;
};

// Scores of `count` ground points given as interleaved (x, y) doubles. The portable version
// does all of them.
void score_portable(const ScoreLookUp& look_up, const double* xy, std::size_t count, double* scores);

// Vectorised versions: they score the first count - count % lanes points and return how many
// they did (0 when the image is narrower than 2 columns). Call only when the CPU has the
// instruction set (simd::cpu_has_avx2(), simd::cpu_has_avx512f()); defined on x86-64 only.
std::size_t score_avx2(const ScoreLookUp& look_up, const double* xy, std::size_t count, double* scores);
std::size_t score_avx512(const ScoreLookUp& look_up, const double* xy, std::size_t count, double* scores);

// Visibility (1.0 / 0.0) of `count` ground points, the batch TsmScoreField::is_observed();
// the same split into a portable version (all points) and vectorised ones (the first
// count - count % lanes; they return how many).
void observed_portable(const ScoreLookUp& look_up, const double* xy, std::size_t count, double* flags);
std::size_t observed_avx2(const ScoreLookUp& look_up, const double* xy, std::size_t count, double* flags);
std::size_t observed_avx512(const ScoreLookUp& look_up, const double* xy, std::size_t count, double* flags);

}  // namespace saferpath::tsm
