#pragma once
// One ONNX network run through OpenCV DNN (DNN_BACKEND_OPENCV, DNN_TARGET_CPU), checked at load
// against the tensor interface its user expects.

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/dnn/dnn.hpp>

#include "onnx_graph_info.h"

namespace saferpath::models {

// The interface a network must have: tensor names and shapes, in the order its user sets
// inputs and reads outputs. A dimension of -1 accepts any fixed size (found at load).
struct ModelSpec {
  std::vector<TensorDecl> inputs;
  std::vector<TensorDecl> outputs;
};

// The message for a missing model file, pointing at the export tool:
// "model file not found: <path> — export it with tools/export_onnx.py (see docs/models.md)".
std::string model_not_found_message(const std::string& path);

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
class OnnxSession {
 public:
  OnnxSession(const std::string& path, ModelSpec spec);
  OnnxSession(const OnnxSession&) = delete;  // one network, one owner
  OnnxSession& operator=(const OnnxSession&) = delete;

  const std::string& path() const { return path_; }
  // The resolved shape of input / output `index` (spec order).
  const std::vector<std::int64_t>& input_shape(std::size_t index) const { return spec_.inputs.at(index).shape; }
  const std::vector<std::int64_t>& output_shape(std::size_t index) const { return spec_.outputs.at(index).shape; }

  // Sets input `index` (spec order): a CV_32F blob whose shape equals input_shape(index)
  // (a blob with the same element count is reshaped). Throws std::invalid_argument otherwise.
  void set_input(std::size_t index, const cv::Mat& blob);

  // Runs the network on the inputs set so far and returns the outputs in spec order, each a
  // CV_32F blob owned by the session until the next forward(). Throws std::runtime_error
  // when OpenCV fails (with its message) or an input was never set.
  const std::vector<cv::Mat>& forward();

 private:
  void check_declared(const GraphInterface& declared);
  void dry_forward();

  std::string path_;
  ModelSpec spec_;
  cv::dnn::Net net_;
  std::vector<cv::String> output_names_;
  std::vector<bool> input_set_;
  std::vector<cv::Mat> outputs_;
};

// A zero-filled CV_32F blob of `shape`.
cv::Mat zero_blob(const std::vector<std::int64_t>& shape);

// The dimensions of a blob as a shape ([rows, cols] for a 2-D matrix).
std::vector<std::int64_t> shape_of(const cv::Mat& blob);

}  // namespace saferpath::models
