#pragma once
#include <opencv2/core/mat.hpp>

#include "saferpath/interface_kind.h"
#include "saferpath/observation.h"

namespace saferpath {

// Estimates relative inverse depth from a camera frame. Owned by a mapper (e.g. TSM).
//
// estimate():
//   In:  the observation; `observation.rgb` is CV_8UC3 in RGB order.
//   Out: CV_32FC1 of the same size as observation.rgb, values in [0, 1], larger = nearer
//        (disparity-like, affine-invariant: not metres).
//   Errors: throws std::exception on failure (missing model, unusable input).
// Thread-safety: one thread at a time per object.
class DepthEstimator : public Stage {
 public:
  static constexpr InterfaceKind kKind = InterfaceKind::kDepth;
  ~DepthEstimator() override;
  virtual cv::Mat estimate(const Observation& observation) = 0;
};

}  // namespace saferpath
