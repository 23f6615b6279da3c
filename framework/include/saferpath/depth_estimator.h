#pragma once
#include <opencv2/core/mat.hpp>

#include "saferpath/interface_kind.h"
#include "saferpath/observation.h"

namespace saferpath {

// Estimates relative inverse depth from a camera frame. Owned by a mapper (e.g. TSM).
//
// estimate():
//   In:  the observation; `observation.rgb` is CV_8UC3 in RGB order. An estimator may read
//        other images instead: `depth` (metric; sim_depth) or `relative_depth` (the caller's
//        own; given_depth), and then works without an RGB image.
//   Out: CV_32FC1 of the same size as observation.rgb — or, when the observation has no RGB
//        image, of the image the estimator read — values in [0, 1], larger = nearer
//        (disparity-like, affine-invariant: not metres). The mapper scales the camera model to
//        the size it maps at (CameraModel::resized), so the image must keep the camera's aspect.
//   Errors: throws std::exception on failure (missing model, unusable input).
// Thread-safety: one thread at a time per object.
class DepthEstimator : public Stage {
 public:
  static constexpr InterfaceKind kKind = InterfaceKind::kDepth;
  ~DepthEstimator() override;
  virtual cv::Mat estimate(const Observation& observation) = 0;
};

}  // namespace saferpath
