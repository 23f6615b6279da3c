// `depth_anything_v2` depth estimator: Depth-Anything-V2 (ViT-S by default) through OpenCV DNN,
// relative inverse depth in [0, 1] for the TSM mapper. docs/algorithms.md, "Learned depth".
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "depth_anything_network.h"
#include "network_input_size.h"
#include "saferpath/depth_estimator.h"
#include "saferpath/plugin.h"

namespace saferpath {
namespace {

std::string size_text(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

class DepthAnythingV2 final : public DepthEstimator {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_path("model", "", "ONNX file of the network, exported for this input size (tools/export_onnx.py; "
                            "docs/models.md)")
        .required();
    s.add_int("input_size", 196,
              "Target side of the network input, a multiple of 14 (upstream 518); the frame is scaled to cover "
              "input_size x input_size keeping its aspect ratio (docs/models.md, measured speed per size)")
        .unit("px").range(14, 4096);
    models::add_backend_parameters(s);
    s.add_check([](const Parameters& p) {
      if (p.get_int("input_size") % 14 != 0) p.fail("input_size", "must be a multiple of 14 (the ViT patch size)");
    });
    return s;
  }

  DepthAnythingV2(const Parameters& p, const PluginContext& context)
      : input_size_(static_cast<int>(p.get_int("input_size"))), logger_(context.logger) {
    network_ = std::make_unique<depth::DepthAnythingNetwork>(p.get_path("model"), models::backend_options(p));
    const cv::Size camera(context.robot->camera.width(), context.robot->camera.height());
    const cv::Size needed = depth::network_input_size(camera, input_size_);
    if (needed != network_->input_size())
      p.fail("input_size", "the model " + network_->path() + " takes " + size_text(network_->input_size()) +
                               " images, but input_size " + std::to_string(input_size_) + " for " +
                               size_text(camera) + " camera frames needs " + size_text(needed) +
                               "; export the graph for that size or change input_size");
    logger_.info("model ", network_->path(), " at ", size_text(needed), " for ", size_text(camera), " frames");
  }

  cv::Mat estimate(const Observation& observation) override {
    const cv::Mat& rgb = observation.rgb;
    if (rgb.empty() || rgb.type() != CV_8UC3)
      throw std::runtime_error("depth_anything_v2: the observation has no CV_8UC3 RGB image");
    const cv::Size needed = depth::network_input_size(rgb.size(), input_size_);
    if (needed != network_->input_size())
      throw std::runtime_error("depth_anything_v2: a " + size_text(rgb.size()) + " frame needs a " +
                               size_text(needed) + " network input at input_size " + std::to_string(input_size_) +
                               ", but the model takes " + size_text(network_->input_size()));
    return network_->estimate(rgb);
  }

 private:
  int input_size_;
  Logger logger_;
  std::unique_ptr<depth::DepthAnythingNetwork> network_;
};

}  // namespace
}  // namespace saferpath

SAFERPATH_REGISTER_PLUGIN(saferpath::DepthAnythingV2, "depth_anything_v2",
                          "Depth-Anything-V2 relative inverse depth in [0, 1] (ONNX via OpenCV DNN)")
