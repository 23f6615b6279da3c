#include "scaling_kernels.h"

#include "lane_dispatch.h"
#include "lanes_one.h"
#include "scaling_lanes.h"

namespace saferpath::refiner {

// 6 arrays of one value per pose and lane, for the widest version.
std::size_t scaling_scratch_size(std::size_t poses) { return 6 * poses * simd::kMaxLanes; }

std::size_t scaling_geometry_portable(const ScalingShape& shape, const double* w, std::size_t count,
                                      double* scratch, double* points, double* tracking, double* smooth) {
  return scaling_geometry<simd::OneLane>(shape, w, count, scratch, points, tracking, smooth);
}

std::size_t scaling_finish_portable(const ScalingShape& shape, const double* w, std::size_t count,
                                    const double* scores, const double* tracking, const double* smooth, double* cost,
                                    double* max_score, unsigned char* feasible) {
  return scaling_finish<simd::OneLane>(shape, w, count, scores, tracking, smooth, cost, max_score, feasible);
}

}  // namespace saferpath::refiner
