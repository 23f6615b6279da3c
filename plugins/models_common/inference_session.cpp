#include "inference_session.h"

#include <filesystem>
#include <stdexcept>

#include "onnx_session.h"
#ifdef SAFERPATH_HAVE_TORCH
#include "torch_session.h"
#endif

namespace saferpath::models {

InferenceSession::~InferenceSession() = default;

void add_backend_parameters(ParameterSchema& s) {
  s.add_enum("backend", "auto", {"auto", "opencv", "torch"},
             "Inference back end: opencv = the ONNX file through OpenCV DNN; torch = its TorchScript twin "
             "(model.onnx -> model.torchscript) through libtorch, faster for every network here; auto = torch where "
             "this build has libtorch and the twin exists, else opencv (docs/models.md, \"Inference back ends\")");
  s.add_int("torch_threads", 1,
            "libtorch intra-op threads for the torch back end (process-wide; measured: 1 is fastest on 2 cores)")
      .range(1, 256);
}

bool torch_backend_available() {
#ifdef SAFERPATH_HAVE_TORCH
  return true;
#else
  return false;
#endif
}

Backend resolve_backend(Backend backend, const std::string& onnx_path) {
  if (backend != Backend::kAuto) return backend;
  std::error_code ec;
  return torch_backend_available() && std::filesystem::is_regular_file(torchscript_path(onnx_path), ec)
             ? Backend::kTorch
             : Backend::kOpenCv;
}

BackendOptions backend_options(const Parameters& p) {
  BackendOptions o;
  const std::string& asked = p.get_enum("backend");
  o.backend = asked == "auto" ? Backend::kAuto : asked == "torch" ? Backend::kTorch : Backend::kOpenCv;
  o.torch_threads = static_cast<int>(p.get_int("torch_threads"));
  if (o.backend == Backend::kTorch && !torch_backend_available())
    p.fail("backend",
           "torch: this build has no libtorch back end; install libtorch-dev (Debian; "
           "scripts/install-deps does) and rebuild, or use backend: opencv");
  return o;
}

std::string torchscript_path(const std::string& onnx_path) {
  return std::filesystem::path(onnx_path).replace_extension(".torchscript").string();
}

std::unique_ptr<InferenceSession> open_session(const std::string& onnx_path, ModelSpec spec,
                                               const BackendOptions& options) {
  if (resolve_backend(options.backend, onnx_path) == Backend::kOpenCv)
    return std::make_unique<OnnxSession>(onnx_path, std::move(spec));
#ifdef SAFERPATH_HAVE_TORCH
  return std::make_unique<TorchSession>(torchscript_path(onnx_path), std::move(spec), options.torch_threads);
#else
  throw std::runtime_error(torchscript_path(onnx_path) +
                           ": the torch back end is not built (install libtorch-dev and rebuild)");
#endif
}

std::string model_not_found_message(const std::string& path) {
  return "model file not found: " + path + " \u2014 export it with tools/export_onnx.py (see docs/models.md)";
}

cv::Mat zero_blob(const std::vector<std::int64_t>& shape) {
  std::vector<int> sizes(shape.begin(), shape.end());
  if (sizes.empty()) sizes.push_back(1);
  return cv::Mat(static_cast<int>(sizes.size()), sizes.data(), CV_32F, cv::Scalar(0));
}

std::vector<std::int64_t> shape_of(const cv::Mat& blob) {
  std::vector<std::int64_t> out;
  for (int i = 0; i < blob.dims; ++i) out.push_back(blob.size[i]);
  return out;
}

std::int64_t element_count(const std::vector<std::int64_t>& shape) {
  std::int64_t n = 1;
  for (std::int64_t d : shape) n *= d;
  return n;
}

bool shape_matches(const std::vector<std::int64_t>& expected, const std::vector<std::int64_t>& found) {
  if (expected.size() != found.size()) return false;
  for (std::size_t i = 0; i < expected.size(); ++i)
    if (expected[i] >= 0 && expected[i] != found[i]) return false;
  return true;
}

}  // namespace saferpath::models
