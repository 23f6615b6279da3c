#pragma once
// A score field with a short-term memory: where the current frame's field has no data (beside
// and behind the camera's view, the blind floor in front of the robot), the newest earlier
// field that observed the point answers, moved into the current robot frame by odometry.

#include <memory>
#include <string>
#include <vector>

#include "saferpath/geometry.h"
#include "saferpath/score_field.h"

namespace saferpath::memory {

// An earlier field and where it was captured.
struct PastField {
  std::shared_ptr<const ScoreField> field;  // robot frame at its capture
  Pose2 capture;                            // odom pose of that capture
};

// Points are in the robot frame at the current capture. For each point p: the current field's
// score when it observes p; otherwise the score of the newest past field (in the given order)
// that observes p after moving it into that field's frame (q = capture_past⁻¹ ∘ capture_now (p));
// otherwise the current field's score (its own out-of-view policy). The gradient comes from
// the field that answered, rotated into the current frame. Immutable; thread-safe.
class MemoryScoreField final : public ScoreField {
 public:
  // `current` must not be null; `past` newest first (null fields are skipped).
  MemoryScoreField(std::shared_ptr<const ScoreField> current, const Pose2& capture, std::vector<PastField> past);

  void score(const Point2* points, std::size_t count, double* scores) const override;
  void score_with_gradient(const Point2* points, std::size_t count, double* scores,
                           Point2* gradients) const override;
  // Observed by the current field or by any remembered one.
  bool is_observed(Point2 point) const override;
  cv::Mat image() const override { return current_->image(); }
  std::string describe() const override;

  using ScoreField::score;

  // Which field answers `point`: -1 the current one (observed, or nothing remembers it),
  // k >= 0 the k-th past field (newest first).
  int source(Point2 point) const;

 private:
  struct Remembered {
    std::shared_ptr<const ScoreField> field;
    Pose2 from_current;  // maps current-frame points into the past field's frame
  };
  // `point` in the frame of remembered field k.
  Point2 in_past(std::size_t k, Point2 point) const { return past_[k].from_current.transform(point); }

  std::shared_ptr<const ScoreField> current_;
  std::vector<Remembered> past_;
};

}  // namespace saferpath::memory
