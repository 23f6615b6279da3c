// The batch look-up with AVX-512F, eight points at a time (saferpath_add_lane_sources).
#include "lanes_avx512.h"
#include "score_lookup_lanes.h"

namespace saferpath::tsm {

std::size_t score_avx512(const ScoreLookUp& look_up, const double* xy, std::size_t count, double* scores) {
  if (look_up.width < 2) return 0;
  return score_lanes<simd::Avx512Lanes>(look_up, xy, count, scores);
}

std::size_t observed_avx512(const ScoreLookUp& look_up, const double* xy, std::size_t count, double* flags) {
  return observed_lanes<simd::Avx512Lanes>(look_up, xy, count, flags);
}

}  // namespace saferpath::tsm
