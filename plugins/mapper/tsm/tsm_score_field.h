#pragma once
// The ScoreField a TSM frame produces: a score image looked up through the robot's camera.

#include <string>

#include <opencv2/core/mat.hpp>

#include "saferpath/camera_model.h"
#include "saferpath/score_field.h"

namespace saferpath::tsm {

// What points without image data score.
struct ViewPolicy {
  // Behind the camera, beside or above the image, or outside its field of view.
  double out_of_view_value = 1.0;
  // In front of the camera and below the bottom edge of the image — the floor between the
  // robot and the bottom row, including beside the robot, where the camera cannot see: true =
  // read the bottom row at the clamped column (the official behaviour; the TSM forces those
  // rows free), false = out_of_view_value.
  bool below_view_reads_bottom_row = true;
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
  void score_with_gradient(const Point2* points, std::size_t count, double* scores,
                           Point2* gradients) const override;
  // True when the point is visible (CameraModel::is_visible) in the score image.
  bool is_observed(Point2 point) const override;
  cv::Mat image() const override { return score_; }
  std::string describe() const override { return description_; }

  using ScoreField::score;

 private:
  // Score of one point; writes d score / d(x, y) to *gradient when it is non-null.
  double evaluate(Point2 point, Point2* gradient) const;
  // True when a pixel has image data under the policy: inside the image and the field of view,
  // or (below_view_reads_bottom_row) anywhere below the image's bottom edge.
  bool readable(const Pixel& pixel, bool in_field_of_view) const;
  // Bilinear value at a pixel (clamped to the pixel centres); the pixel-space derivatives go to
  // ds_du/ds_dv when non-null (0 along a clamped axis).
  double interpolate(double u, double v, double* ds_du, double* ds_dv) const;

  cv::Mat score_;
  CameraModel camera_;
  GroundProjector projector_;
  ViewPolicy policy_;
  std::string description_;
  const float* data_ = nullptr;
  int width_ = 0, height_ = 0;
  std::size_t stride_ = 0;  // floats per row
};

}  // namespace saferpath::tsm
