#pragma once
// One learned network behind one interface, run by the inference back end a config chooses:
// `opencv` (the ONNX file through OpenCV DNN, onnx_session.h) or `torch` (its TorchScript twin
// through libtorch, torch_session.h; built only when libtorch was found). docs/models.md,
// "Inference back ends".

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "onnx_graph_info.h"
#include "saferpath/parameters.h"

namespace saferpath::models {

// The interface a network must have: tensor names and shapes, in the order its user sets
// inputs and reads outputs. A dimension of -1 accepts any fixed size (found at load).
struct ModelSpec {
  std::vector<TensorDecl> inputs;
  std::vector<TensorDecl> outputs;
};

enum class Backend {
  kAuto,    // torch where this build has it and the network's TorchScript twin exists, else opencv
  kOpenCv,  // the ONNX file through OpenCV DNN
  kTorch,   // the TorchScript twin through libtorch
};

// How a session runs. These member defaults are the library's, for programs and tests that open
// a session themselves (OpenCV, one thread: the same on every build); a configuration block
// gets the schema's instead (backend: auto) through backend_options(). Not a second default of
// one key: two callers, two documented defaults.
struct BackendOptions {
  Backend backend = Backend::kOpenCv;
  int torch_threads = 1;  // libtorch intra-op threads (process-wide; set before every forward)
};

// `backend` (auto | opencv | torch, default auto) and `torch_threads`, with the learned plugins'
// common descriptions.
void add_backend_parameters(ParameterSchema& schema);
// The options those parameters give (auto stays kAuto: resolve_backend() decides per file).
// Fails on `backend` ("torch" in a build without libtorch: the message names the package).
BackendOptions backend_options(const Parameters& parameters);

// True when this build has the `torch` back end.
bool torch_backend_available();

// The back end that runs the network `onnx_path`: `backend` itself, or for kAuto kTorch where
// this build has it and torchscript_path(onnx_path) is a file, else kOpenCv.
Backend resolve_backend(Backend backend, const std::string& onnx_path);

// The TorchScript file the `torch` back end reads for an ONNX file: the same path with the
// extension .torchscript (model.onnx -> model.torchscript).
std::string torchscript_path(const std::string& onnx_path);

// A loaded network whose interface has been checked against a ModelSpec.
// Thread-safety: one thread at a time.
class InferenceSession {
 public:
  virtual ~InferenceSession();
  InferenceSession(const InferenceSession&) = delete;  // one network, one owner
  InferenceSession& operator=(const InferenceSession&) = delete;

  // The file it was loaded from.
  const std::string& path() const { return path_; }
  // The resolved shape of input / output `index` (spec order).
  const std::vector<std::int64_t>& input_shape(std::size_t index) const { return spec_.inputs.at(index).shape; }
  const std::vector<std::int64_t>& output_shape(std::size_t index) const { return spec_.outputs.at(index).shape; }

  // Sets input `index` (spec order): a CV_32F blob whose shape equals input_shape(index)
  // (a continuous blob with the same element count is reshaped). The data is copied. Throws
  // std::invalid_argument otherwise.
  virtual void set_input(std::size_t index, const cv::Mat& blob) = 0;

  // Runs the network on the inputs set so far; the outputs in spec order, CV_32F blobs of
  // output_shape(i), owned by the session until the next forward(). Throws std::runtime_error
  // (naming the file) when the back end fails or an input was never set.
  virtual const std::vector<cv::Mat>& forward() = 0;

 protected:
  InferenceSession(std::string path, ModelSpec spec) : path_(std::move(path)), spec_(std::move(spec)) {}

  std::string path_;
  ModelSpec spec_;  // wildcards resolved by the back end at load
};

// Opens `onnx_path` on resolve_backend(options.backend, onnx_path): the ONNX file itself for
// `opencv`, torchscript_path(onnx_path) for `torch`. Throws std::runtime_error as the back end's session
// does (a missing file names the tool that exports it), or when `torch` is not built.
std::unique_ptr<InferenceSession> open_session(const std::string& onnx_path, ModelSpec spec,
                                               const BackendOptions& options);

// A zero-filled CV_32F blob of `shape`.
cv::Mat zero_blob(const std::vector<std::int64_t>& shape);

// The dimensions of a blob as a shape ([rows, cols] for a 2-D matrix).
std::vector<std::int64_t> shape_of(const cv::Mat& blob);

// The number of elements of a shape.
std::int64_t element_count(const std::vector<std::int64_t>& shape);

// True when `found` has the dimensions `expected` asks for (-1 accepts any size).
bool shape_matches(const std::vector<std::int64_t>& expected, const std::vector<std::int64_t>& found);

// The message for a missing model file, pointing at the export tool:
// "model file not found: <path> — export it with tools/export_onnx.py (see docs/models.md)".
std::string model_not_found_message(const std::string& path);

}  // namespace saferpath::models
