#pragma once
// The ScoreField a TSM frame produces: a score image looked up through the robot's camera.

#include <optional>
#include <string>

#include <opencv2/core/mat.hpp>

#include "saferpath/camera_model.h"
#include "saferpath/score_field.h"
#include "score_lookup.h"

namespace saferpath::tsm {

// What points without image data score. The member defaults are the field's own
// (for fields built directly, as in tests): the tsm mapper sets every member from its schema
// (out_of_view, below_view, floor_under_robot: true, which this struct's 0 near_floor_behind
// does not assume).
struct ViewPolicy {
  // Behind the camera, beside or above the image, or outside its field of view.
  double out_of_view_value = 1.0;
  // The floor between the robot and the nearest floor the camera sees (x in [0, near) in the
  // robot frame), where the camera is blind: true = read the floor at the same lateral offset at
  // that nearest visible distance (the TSM forces the bottom rows free); points still below the
  // image read the clamped bottom row. false = below_view_value.
  bool below_view_reads_bottom_row = true;
  // The near-floor rule also covers the floor under the robot behind the camera,
  // x in [-near_floor_behind, 0): the robot stands on it, so it is floor (0 = from x = 0 only).
  double near_floor_behind = 0.0;
  // Score of points in front of the camera but below the image when they do not read the
  // bottom row (the camera's blind zone: +1 occupied, -1 free, or any score in between);
  // unset = out_of_view_value.
  std::optional<double> below_view_value{};
  // The score below the image when it is not read: below_view_value or out_of_view_value.
  double below_value() const { return below_view_value.value_or(out_of_view_value); }
};

// Ground point (robot frame at capture) -> pixel through `camera` (whose size must equal the
// score image's) -> bilinear interpolation of the score image with pixel centres at integers
// and constant extrapolation over the half-pixel border. Non-finite points score +1.
// Thread-safety: immutable; all methods may be called concurrently.
class TsmScoreField final : public ScoreField {
 public:
  // `score`: CV_32FC1 in [-1, 1] (kept by reference, must not be modified afterwards).
  // Throws std::invalid_argument when the sizes disagree or the image is not CV_32FC1.
  TsmScoreField(cv::Mat score, const CameraModel& camera, const ViewPolicy& policy, std::string description);

  void score(const Point2* points, std::size_t count, double* scores) const override;
  // Exact: the bilinear gradient in pixel space times the projection Jacobian d(u,v)/d(x,y).
  // Points scored by the policy, or lying on the clamped border along an axis, have zero
  // derivative (along that axis).
  void score_with_gradient(const Point2* points, std::size_t count, double* scores, Point2* gradients) const override;
  // True when the point is visible in the score image: in front of the camera, inside its field
  // of view and inside the image (the half-pixel border included), through the same
  // GroundProjector as the batch look-up (CameraModel::is_visible's rule).
  bool is_observed(Point2 point) const override;
  // The same per point, without the projection's Jacobian (what the fused fields call per
  // refiner look-up).
  void observed(const Point2* points, std::size_t count, unsigned char* flags) const override;
  cv::Mat image() const override { return score_; }
  // What the batch look-up of score() reads (for tests and benchmarks of score_lookup.h).
  const ScoreLookUp& look_up() const { return look_up_; }
  std::string describe() const override { return description_; }

  using ScoreField::score;

 private:
  // Score of one point; writes d score / d(x, y) to *gradient when it is non-null.
  double evaluate(Point2 point, Point2* gradient) const;
  // The point actually looked up for `p`: p itself, or — for a point in front of the robot but
  // nearer than the nearest floor the camera sees — the floor at that distance and the same
  // lateral offset.
  Point2 near_floor_query(Point2 p) const;
  // True when a pixel has image data under the policy: inside the image and the field of view,
  // or (below_view_reads_bottom_row) anywhere below the image's bottom edge.
  bool readable(const Pixel& pixel, bool in_field_of_view) const;
  // Bilinear value at a pixel (clamped to the pixel centres); the pixel-space derivatives go to
  // ds_du/ds_dv when non-null (0 along a clamped axis).
  double interpolate(double u, double v, double* ds_du, double* ds_dv) const;

  cv::Mat score_;
  CameraModel camera_;
  ViewPolicy policy_;
  std::string description_;
  ScoreLookUp look_up_;        // the image, its size and the policy's values, as both look-ups read them
  GroundProjector projector_;  // the camera's ground projection, for is_observed()
};

}  // namespace saferpath::tsm
