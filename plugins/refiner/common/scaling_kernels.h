#pragma once
// The per-sample arithmetic of ScalingObjective (scaling_objective.h) as plain data and one
// function per instruction set: the tube points and the tracking and smoothness sums of a
// sample W = diag(w_x, w_y) (geometry), and J and feasibility from its tube scores (finish).
// The vector versions work on 4 (AVX2) or 8 (AVX-512) samples side by side and give bit for
// bit the results of the portable one (scaling_lanes.h).
//
// Layout of the tube points and scores: samples come in groups of the version's lane count L
// (the portable version: L = 1); point i of lane s of group g is element g L P + i L + s,
// where P = point_count.

#include <cstddef>

namespace saferpath::refiner {

// What the arithmetic reads: the guidance and the objective's settings. Plain data.
struct ScalingShape {
  std::size_t poses = 0;  // n >= 1
  const double* gx = nullptr;  // guidance positions (robot frame at capture), n of each
  const double* gy = nullptr;
  const double* qx = nullptr;  // unit vectors of the guidance headings, n of each
  const double* qy = nullptr;
  const double* lateral = nullptr;  // offsets across the tube, lateral_count of them
  std::size_t lateral_count = 0;
  int interpolation = 0;            // stations inside each segment
  std::size_t first_pose = 0;       // first pose with a station
  std::size_t point_count = 0;      // tube points per sample (tube_point_count())
  double q_x = 0, q_y = 0, q_theta = 0;  // tracking weights
  double limit = 0;                      // a tube point is over when its score exceeds it
  double safety_weight = 0, regularization_weight = 0, smoothness_weight = 0, penalty_weight = 0;
};

// Doubles of scratch memory the geometry functions need for `poses` poses.
std::size_t scaling_scratch_size(std::size_t poses);

// Geometry of the samples w[0, count) (w: interleaved (w_x, w_y)): writes their tube points
// (interleaved (x, y), layout above) and their tracking and smoothness sums. The vector
// versions do the first count - count % L samples and return how many they did.
std::size_t scaling_geometry_portable(const ScalingShape& shape, const double* w, std::size_t count,
                                      double* scratch, double* points, double* tracking, double* smooth);
std::size_t scaling_geometry_avx2(const ScalingShape& shape, const double* w, std::size_t count, double* scratch,
                                  double* points, double* tracking, double* smooth);
std::size_t scaling_geometry_avx512(const ScalingShape& shape, const double* w, std::size_t count, double* scratch,
                                    double* points, double* tracking, double* smooth);

// J, the largest tube score and feasibility (1 or 0) of the samples w[0, count) from their
// sums and tube scores (layout above). Vector versions as above.
std::size_t scaling_finish_portable(const ScalingShape& shape, const double* w, std::size_t count,
                                    const double* scores, const double* tracking, const double* smooth, double* cost,
                                    double* max_score, unsigned char* feasible);
std::size_t scaling_finish_avx2(const ScalingShape& shape, const double* w, std::size_t count, const double* scores,
                                const double* tracking, const double* smooth, double* cost, double* max_score,
                                unsigned char* feasible);
std::size_t scaling_finish_avx512(const ScalingShape& shape, const double* w, std::size_t count, const double* scores,
                                  const double* tracking, const double* smooth, double* cost, double* max_score,
                                  unsigned char* feasible);

}  // namespace saferpath::refiner
