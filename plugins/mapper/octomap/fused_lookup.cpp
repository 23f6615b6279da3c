#include "fused_lookup.h"

#include "fused_lookup_lanes.h"
#include "lanes_one.h"

namespace saferpath::octomap_memory {

void fuse_portable(const FusedLookUp& look_up, const double* xy, std::size_t count, const double* current,
                   const double* in_view, double* scores) {
  fuse_lanes<simd::OneLane>(look_up, xy, count, current, in_view, scores);
}

}  // namespace saferpath::octomap_memory
