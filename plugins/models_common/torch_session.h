#pragma once
// The `torch` inference back end: a TorchScript file (traced and frozen by the export tools)
// run through libtorch in inference mode. Built only when libtorch is found (SAFERPATH_HAVE_TORCH).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "inference_session.h"

namespace saferpath::models {

// A loaded, checked TorchScript network.
//
// TorchScript keeps no tensor names, so the export tools store the interface in the file
// (extra file `saferpath_interface.json`: inputs and outputs as [name, shape] in call and
// return order). Construction loads `path` and checks, throwing std::runtime_error (messages
// start with the path unless the file is missing):
//   1. the file exists ("model file not found: ... export it with tools/export_onnx.py ...");
//   2. libtorch loads it and it carries the interface ("not a SaferPath TorchScript file");
//   3. the interface has exactly the names of `spec` and the inputs its shapes (wildcards -1
//      resolved from the file);
//   4. a dry forward on zero inputs runs and gives outputs of the spec's shapes (then two
//      warm-up forwards, so that the executor's profiling runs are not a frame's).
// Inputs are passed by name (spec order need not be call order).
//
// `threads`: libtorch's intra-op threads, a process-wide setting that forward() re-applies when
// another caller changed it; OpenBLAS's threads (libtorch's BLAS on Debian) are set to the same
// count at load, also process-wide. Thread-safety: one thread at a time.
class TorchSession final : public InferenceSession {
 public:
  TorchSession(const std::string& path, ModelSpec spec, int threads);
  ~TorchSession() override;
  void set_input(std::size_t index, const cv::Mat& blob) override;
  const std::vector<cv::Mat>& forward() override;

 private:
  struct Module;  // the libtorch objects, kept out of this header

  int threads_;
  std::unique_ptr<Module> module_;
  std::vector<std::size_t> input_position_;   // spec input i -> call position
  std::vector<std::size_t> output_position_;  // spec output i -> return position
  std::vector<cv::Mat> inputs_;               // by spec order; empty = not set
  std::vector<cv::Mat> outputs_;              // by spec order
};

}  // namespace saferpath::models
