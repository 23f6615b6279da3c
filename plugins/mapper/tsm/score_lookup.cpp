#include "score_lookup.h"

#include "lanes_one.h"
#include "score_lookup_lanes.h"

namespace saferpath::tsm {

void score_portable(const ScoreLookUp& look_up, const double* xy, std::size_t count, double* scores) {
  score_lanes<simd::OneLane>(look_up, xy, count, scores);
}

void observed_portable(const ScoreLookUp& look_up, const double* xy, std::size_t count, double* flags) {
  observed_lanes<simd::OneLane>(look_up, xy, count, flags);
}

}  // namespace saferpath::tsm
