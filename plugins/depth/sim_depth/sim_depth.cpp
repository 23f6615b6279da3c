// `sim_depth` depth estimator: the observation's metric depth turned into relative inverse
// depth in [0, 1] (larger = nearer), optionally noisy and blurred — a stand-in for
// Depth-Anything-V2 in simulation, where the renderer provides metric depth.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "saferpath/depth_estimator.h"
#include "saferpath/plugin.h"

namespace saferpath {
namespace {

class SimDepth final : public DepthEstimator {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_double("near_clip", 0.05, "Depths below this are clamped to it before inversion")
        .unit("m").greater_than(0.0);
    s.add_double("far_clip", 100.0,
                 "Depths above this, and non-positive, infinite or NaN depths (nothing hit), count as this far")
        .unit("m").greater_than(0.0);
    s.add_enum("normalisation", "minmax", {"minmax", "clip_range"},
               "minmax: per-frame (d - min) / (max - min) of the inverse depth, like the official "
               "post-processing of Depth-Anything-V2 (a constant frame gives 0); clip_range: "
               "(1/z - 1/far_clip) / (1/near_clip - 1/far_clip), the same scale every frame");
    s.add_double("blur_sigma", 0.0, "Gaussian blur of the inverse depth, 0 = off").unit("px").range(0.0, 50.0);
    s.add_double("noise_stddev", 0.0,
                 "Standard deviation of additive Gaussian noise after normalisation (result clipped to [0, 1]); "
                 "seeded from the plugin's seed")
        .range(0.0, 1.0);
    s.add_check([](const Parameters& p) {
      if (!(p.get_double("near_clip") < p.get_double("far_clip")))
        p.fail("near_clip", "must be less than far_clip (" + p.value_text("far_clip") + ")");
    });
    return s;
  }

  SimDepth(const Parameters& p, const PluginContext& context)
      : near_(p.get_double("near_clip")),
        far_(p.get_double("far_clip")),
        fixed_range_(p.get_enum("normalisation") == "clip_range"),
        blur_sigma_(p.get_double("blur_sigma")),
        noise_stddev_(p.get_double("noise_stddev")),
        rng_(context.seed == 0 ? 0x9e3779b97f4a7c15ULL : context.seed) {}

  cv::Mat estimate(const Observation& observation) override {
    const cv::Mat& depth = observation.depth;
    if (depth.empty())
      throw std::runtime_error("sim_depth: the observation has no metric depth image (Observation::depth); "
                               "use a depth-providing source such as the simulator");
    if (depth.type() != CV_32FC1 && depth.type() != CV_64FC1)
      throw std::runtime_error("sim_depth: Observation::depth must be CV_32FC1 metres, got type " +
                               std::to_string(depth.type()));
    invert(depth);
    const cv::Size out_size = observation.rgb.empty() ? depth.size() : observation.rgb.size();
    if (inverse_.size() != out_size) {
      const bool shrinking = out_size.area() < inverse_.size().area();
      cv::resize(inverse_, resized_, out_size, 0, 0, shrinking ? cv::INTER_AREA : cv::INTER_LINEAR);
      cv::swap(inverse_, resized_);
    }
    if (blur_sigma_ > 0.0) cv::GaussianBlur(inverse_, inverse_, cv::Size(), blur_sigma_, blur_sigma_, cv::BORDER_REPLICATE);
    normalise();
    cv::Mat out = inverse_.clone();  // the caller owns the result
    if (noise_stddev_ > 0.0) {
      noise_.create(out.size(), CV_32FC1);
      rng_.fill(noise_, cv::RNG::NORMAL, 0.0, noise_stddev_);
      out += noise_;
      cv::min(cv::max(out, 0.0), 1.0, out);
    }
    return out;
  }

 private:
  // inverse_ = 1 / clamp(z, near, far), with unusable depths counted as far.
  void invert(const cv::Mat& depth) {
    inverse_.create(depth.size(), CV_32FC1);
    const float inv_far = static_cast<float>(1.0 / far_);
    for (int row = 0; row < depth.rows; ++row) {
      float* out = inverse_.ptr<float>(row);
      for (int col = 0; col < depth.cols; ++col) {
        const double z = depth.type() == CV_32FC1 ? depth.at<float>(row, col) : depth.at<double>(row, col);
        out[col] = (z > 0.0 && z <= far_) ? static_cast<float>(1.0 / std::max(z, near_)) : inv_far;
      }
    }
  }

  void normalise() {
    double lo = 1.0 / far_, hi = 1.0 / near_;
    if (!fixed_range_) cv::minMaxLoc(inverse_, &lo, &hi);
    const double span = hi - lo;
    if (!(span > 1e-12)) {
      inverse_.setTo(0.0f);
      return;
    }
    inverse_.convertTo(inverse_, CV_32FC1, 1.0 / span, -lo / span);
    if (fixed_range_) cv::min(cv::max(inverse_, 0.0), 1.0, inverse_);
  }

  double near_, far_;
  bool fixed_range_;
  double blur_sigma_, noise_stddev_;
  cv::RNG rng_;
  cv::Mat inverse_, resized_, noise_;  // reused between frames
};

}  // namespace
}  // namespace saferpath

SAFERPATH_REGISTER_PLUGIN(saferpath::SimDepth, "sim_depth",
                          "Relative inverse depth in [0, 1] from the observation's metric depth (simulation stand-in for Depth-Anything-V2)")
