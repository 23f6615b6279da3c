#pragma once
// A Gaussian-smoothed view of a score field, for gradient-based refiners: the TSM's field is
// clipped (flat +1 out of view and inside obstacles, flat -1 far from them with fixed_scale),
// so its gradient is zero on those plateaus by construction; smoothing gives a gradient within
// a few sigma of every edge. Answers are still verified on the unsmoothed field.

#include <cstddef>
#include <string>

#include "saferpath/score_field.h"

namespace saferpath::refiner {

// S_sigma(p) = E[S(p + sigma e)], e ~ N(0, I), by the 3-point Gauss-Hermite rule on each axis
// (nodes 0 and +-sqrt(3) sigma, weights 2/3 and 1/6: exact for polynomials of degree <= 5),
// i.e. 9 look-ups of the base field per point. Its gradient is the same weighted sum of the base
// field's gradients. A convex combination, so values stay in [-1, 1]; non-finite points score
// +1 as the base field's do. Immutable and thread-safe if the base field is; the base field
// must outlive it.
class SmoothedScoreField final : public ScoreField {
 public:
  // sigma > 0 (metres).
  SmoothedScoreField(const ScoreField& base, double sigma);

  void score(const Point2* points, std::size_t count, double* scores) const override;
  void score_with_gradient(const Point2* points, std::size_t count, double* scores,
                           Point2* gradients) const override;
  bool is_observed(Point2 point) const override { return base_.is_observed(point); }
  void observed(const Point2* points, std::size_t count, unsigned char* flags) const override {
    base_.observed(points, count, flags);
  }
  cv::Mat image() const override { return base_.image(); }
  std::string describe() const override;

  using ScoreField::score;

 private:
  const ScoreField& base_;
  double sigma_;
};

}  // namespace saferpath::refiner
