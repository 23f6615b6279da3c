#pragma once
// Depth-Anything-V2 on an inference back end (OpenCV DNN or libtorch): an RGB frame to relative inverse depth in [0,
// 1].

#include <memory>
#include <string>

#include <opencv2/core/mat.hpp>

#include "inference_session.h"

namespace saferpath::depth {

// Loads an ONNX file with input image [1, 3, h, w] and output depth [1, h, w] (one fixed size
// per export). Throws std::runtime_error as OnnxSession does.
// Thread-safety: one thread at a time.
class DepthAnythingNetwork {
 public:
  explicit DepthAnythingNetwork(const std::string& path, const models::BackendOptions& backend = {});

  // The size the graph takes (width x height).
  cv::Size input_size() const { return input_size_; }
  const std::string& path() const { return session_->path(); }

  // `rgb` (CV_8UC3, RGB) resized to input_size() with INTER_CUBIC on [0, 1] values,
  // ImageNet-normalised; the network's output resized back to the frame's size with
  // INTER_LINEAR and min-max normalised to [0, 1] (all 0 for a constant output). Larger =
  // nearer. Returns CV_32FC1 of the frame's size.
  cv::Mat estimate(const cv::Mat& rgb);

  // The network's raw output for `rgb` (preprocessed as estimate() does): CV_32FC1 of
  // input_size(), relative inverse depth in the network's own scale.
  cv::Mat infer_raw(const cv::Mat& rgb);

 private:
  std::unique_ptr<models::InferenceSession> session_;
  cv::Size input_size_;
};

}  // namespace saferpath::depth
