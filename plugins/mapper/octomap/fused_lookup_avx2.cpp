// The batch fusion with AVX2, four points at a time (saferpath_add_lane_sources).
#include "fused_lookup_lanes.h"
#include "lanes_avx2.h"

namespace saferpath::octomap_memory {

std::size_t fuse_avx2(const FusedLookUp& look_up, const double* xy, std::size_t count, const double* current,
                      const double* in_view, double* scores) {
  if (look_up.cols < 2) return 0;
  return fuse_lanes<simd::Avx2Lanes>(look_up, xy, count, current, in_view, scores);
}

}  // namespace saferpath::octomap_memory
