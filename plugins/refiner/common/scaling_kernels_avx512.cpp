// ScalingObjective's per-sample arithmetic with AVX-512F, eight samples at a time (saferpath_add_lane_sources).
#include "lanes_avx512.h"
#include "scaling_lanes.h"

namespace saferpath::refiner {

std::size_t scaling_geometry_avx512(const ScalingShape& shape, const double* w, std::size_t count, double* scratch,
                                  double* points, double* tracking, double* smooth) {
  return scaling_geometry<simd::Avx512Lanes>(shape, w, count, scratch, points, tracking, smooth);
}

std::size_t scaling_finish_avx512(const ScalingShape& shape, const double* w, std::size_t count, const double* scores,
                                const double* tracking, const double* smooth, double* cost, double* max_score,
                                unsigned char* feasible) {
  return scaling_finish<simd::Avx512Lanes>(shape, w, count, scores, tracking, smooth, cost, max_score, feasible);
}

}  // namespace saferpath::refiner
