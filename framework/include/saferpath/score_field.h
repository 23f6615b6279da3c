#pragma once
// Query interface over a signed traversability score in the robot frame.

#include <cstddef>
#include <string>

#include <opencv2/core/mat.hpp>

#include "saferpath/geometry.h"

namespace saferpath {

// The score between free floor and obstacle in every score field (below: free; above: obstacle).
// Thresholds that mean "an obstacle" use it by name; the refiners' δ (`threshold`) is a
// parameter because it is a margin chosen per method (docs/configuration.md, "Safety thresholds").
constexpr double kObstacleBoundary = 0.0;

// Signed traversability score of ground points, expressed in the robot frame at the capture
// of the frame it was built from. Values in [-1, 1]: negative = free (more negative = farther
// from obstacles), positive = obstacle, 0 = boundary. Points the field knows nothing about
// (outside the camera view, behind it) get the value of the producer's out-of-view policy.
//
// Thread-safety: a field is immutable once returned by a mapper; every method is const and
// may be called from several threads at once.
class ScoreField {
 public:
  virtual ~ScoreField();

  // Writes the score of points[i] to scores[i] for i < count. Must not throw for any finite
  // input; non-finite points score +1 (treated as obstacle).
  virtual void score(const Point2* points, std::size_t count, double* scores) const = 0;

  // Score and its gradient d score / d (x, y) per point, for gradient-based solvers. The
  // default differentiates score() by central differences with step `gradient_step()`;
  // implementations with an analytic form (bilinear interpolation) override it exactly.
  virtual void score_with_gradient(const Point2* points, std::size_t count, double* scores,
                                   Point2* gradients) const;

  // True when the field has measured data at the point (e.g. inside the camera view).
  virtual bool is_observed(Point2 point) const = 0;

  // Batch is_observed(): writes is_observed(points[i]) (1 or 0) to flags[i] for i < count.
  // The default calls is_observed() per point; fields with a cheaper batch form (the TSM's
  // projection without its Jacobian) override it with the same answers.
  virtual void observed(const Point2* points, std::size_t count, unsigned char* flags) const;

  // A picture of the field for visualisation: CV_32FC1 in [-1, 1] (image space for a camera
  // mapper, a metric grid for a grid mapper) or empty when there is none.
  virtual cv::Mat image() const { return {}; }

  // Short description of where the field came from, for logs ("tsm 96x96", "all free").
  virtual std::string describe() const = 0;

  // Single-point convenience over score().
  double score(Point2 point) const;

 protected:
  // Step (metres) of the default finite-difference gradient.
  virtual double gradient_step() const { return 1e-3; }
};

// A field that is the same everywhere: `value` at every point, observed everywhere.
// Used by the `none` mapper (value -1: all free, the "w/o TSM" ablation).
class UniformScoreField final : public ScoreField {
 public:
  explicit UniformScoreField(double value) : value_(value) {}
  void score(const Point2* points, std::size_t count, double* scores) const override;
  void score_with_gradient(const Point2* points, std::size_t count, double* scores,
                           Point2* gradients) const override;
  bool is_observed(Point2) const override { return true; }
  void observed(const Point2*, std::size_t count, unsigned char* flags) const override;
  std::string describe() const override;

 private:
  double value_;
};

}  // namespace saferpath
