#pragma once
// The field the `octomap` mapper returns: the current frame's field, fused conservatively with
// a snapshot of the metric memory (docs/algorithms.md, "Metric memory").

#include <memory>
#include <string>
#include <vector>

#include "fused_lookup.h"
#include "occupancy_memory.h"
#include "saferpath/score_field.h"

namespace saferpath::octomap_memory {

// How a point inside the current view is scored where the memory knows it too.
enum class InViewFusion {
  kMax,      // the larger (more conservative) of the frame's score and the memory's
  kCurrent,  // the frame's score alone (the memory answers only outside the view)
};

// What a point neither the current frame nor the memory has observed scores.
struct UnobservedPolicy {
  enum class Kind { kCurrent, kValue };
  Kind kind = Kind::kCurrent;  // kCurrent: the current field's own value (its view policies)
  double value = 1.0;          // kValue: this score (+1 obstacle, -1 free)
};

// Fused score of a ground point p (robot frame at capture):
//   p in the current view   -> max(current(p), memory(p)) where the memory knows p (kMax), else
//                              current(p)
//   p out of view, known    -> memory(p)
//   p never observed        -> the unobserved policy
// "In view" is current->is_observed(p); memory(p) is the bilinear interpolation of the grid's
// scores at p in the odometry frame (capture ∘ p), "known" is the known flag of the grid
// column p falls in. Non-finite points score +1. Immutable; thread-safe.
class OctomapScoreField final : public ScoreField {
 public:
  OctomapScoreField(std::shared_ptr<const ScoreField> current, Pose2 capture, MetricGrid grid,
                    UnobservedPolicy unobserved, std::string description, InViewFusion in_view = InViewFusion::kMax);

  void score(const Point2* points, std::size_t count, double* scores) const override;
  // Exact where the fused value is one branch's: that branch's gradient (the memory's bilinear
  // gradient rotated into the robot frame); zero on constant policies.
  void score_with_gradient(const Point2* points, std::size_t count, double* scores, Point2* gradients) const override;
  // Observed by the current frame or known to the memory.
  bool is_observed(Point2 point) const override;
  void observed(const Point2* points, std::size_t count, unsigned char* flags) const override;
  // The current frame's picture (the frame figures show what the camera sees).
  cv::Mat image() const override { return current_->image(); }
  std::string describe() const override { return description_; }

  // The memory alone at p (robot frame): true and its score (and gradient, when non-null) when
  // the memory knows p. For tests and the overlays.
  bool memory_score(Point2 point, double& score, Point2* gradient) const;
  const MetricGrid& grid() const { return grid_; }
  // What the batch fusion of score() reads (for tests of fused_lookup.h).
  const FusedLookUp& look_up() const { return look_up_; }

  using ScoreField::score;

 private:
  // Fuses one point given the current field's score, visibility and gradient.
  double fuse(Point2 point, double current, bool in_view, Point2 current_gradient, Point2* gradient) const;

  std::shared_ptr<const ScoreField> current_;
  Pose2 capture_;
  std::vector<float> known_;  // grid_.known as 0/1 floats, one float of padding (FusedLookUp)
  FusedLookUp look_up_;       // what the batch fusion reads
  double cos_, sin_;
  MetricGrid grid_;
  UnobservedPolicy unobserved_;
  std::string description_;
  InViewFusion in_view_;
};

}  // namespace saferpath::octomap_memory
