#pragma once
// The `opencv` inference back end: one ONNX network run through OpenCV DNN (DNN_BACKEND_OPENCV,
// DNN_TARGET_CPU), checked at load against the tensor interface its user expects.

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/dnn/dnn.hpp>

#include "inference_session.h"
#include "onnx_graph_info.h"

namespace saferpath::models {

// A loaded, checked network.
//
// Construction loads `path` and checks, in this order, throwing std::runtime_error (messages
// start with the file path unless the file is missing):
//   1. the file exists (model_not_found_message());
//   2. it is an ONNX model ("<path>: not an ONNX model ...");
//   3. its declared inputs and outputs have exactly the names of `spec` and the inputs the
//      shapes of `spec` ("<path>: inputs: expected <spec>; found <file>");
//   4. OpenCV imports it ("<path>: OpenCV DNN cannot import it: ...");
//   5. a dry forward on zero inputs runs and gives outputs of the shapes of `spec`.
// Wildcard (-1) dimensions of `spec` are then resolved: see input_shape(), output_shape().
//
// Thread-safety: one thread at a time (OpenCV's Net is not re-entrant); OpenCV's own worker
// threads follow cv::setNumThreads().
class OnnxSession final : public InferenceSession {
 public:
  OnnxSession(const std::string& path, ModelSpec spec);

  // OpenCV copies the blob at setInput.
  void set_input(std::size_t index, const cv::Mat& blob) override;
  // Errors carry OpenCV's message.
  const std::vector<cv::Mat>& forward() override;

 private:
  void check_declared(const GraphInterface& declared);
  void dry_forward();

  cv::dnn::Net net_;
  std::vector<cv::String> output_names_;
  std::vector<bool> input_set_;
  std::vector<cv::Mat> outputs_;
};

}  // namespace saferpath::models
