#include "torch_session.h"

#include <filesystem>
#include <stdexcept>
#include <utility>

#include <ATen/Parallel.h>
#include <dlfcn.h>
#include <nlohmann/json.hpp>
#include <torch/script.h>

namespace saferpath::models {

struct TorchSession::Module {
  torch::jit::Module module;
};

namespace {

constexpr const char* kInterfaceFile = "saferpath_interface.json";
// Forwards after the dry one at load (measured: the second and third forward of a frozen traced
// graph can take several times the steady time while the executor profiles and optimises).
constexpr int kWarmUpRuns = 2;

// [[name, [d0, d1, ...]], ...] -> TensorDecls.
std::vector<TensorDecl> tensors_of(const nlohmann::json& list) {
  std::vector<TensorDecl> out;
  for (const auto& entry : list)
    out.push_back({entry.at(0).get<std::string>(), entry.at(1).get<std::vector<std::int64_t>>()});
  return out;
}

// Position of each wanted tensor in `declared`, matched by name; throws naming both lists.
std::vector<std::size_t> positions(const std::string& path, const char* what, std::vector<TensorDecl>& wanted,
                                   const std::vector<TensorDecl>& declared, bool check_shapes) {
  std::vector<std::size_t> out;
  bool same = wanted.size() == declared.size();
  for (const TensorDecl& w : wanted) {
    std::size_t k = 0;
    while (k < declared.size() && declared[k].name != w.name) ++k;
    same = same && k < declared.size();
    out.push_back(k);
  }
  if (!same)
    throw std::runtime_error(path + ": " + what + ": expected " + describe(wanted) + "; found " + describe(declared));
  if (check_shapes)
    for (std::size_t i = 0; i < wanted.size(); ++i) {
      const TensorDecl& have = declared[out[i]];
      if (!shape_matches(wanted[i].shape, have.shape))
        throw std::runtime_error(path + ": input " + wanted[i].name + ": expected shape " + describe(wanted[i]) +
                                 "; found " + describe(have));
      wanted[i].shape = have.shape;
    }
  return out;
}

// Debian's libtorch does its matrix products with OpenBLAS, whose pthreads build keeps a thread
// pool of its own (every core by default) beside libtorch's intra-op threads and serialises
// concurrent callers: two networks on two threads (a concurrent mapper) then wait for each
// other. Its thread count follows the session's where the symbol is there (process-wide).
void set_blas_threads(int threads) {
  using SetThreads = void (*)(int);
  if (void* symbol = dlsym(RTLD_DEFAULT, "openblas_set_num_threads")) reinterpret_cast<SetThreads>(symbol)(threads);
}

cv::Mat to_blob(const at::Tensor& tensor) {
  const at::Tensor t = tensor.to(at::kFloat).contiguous();
  std::vector<int> sizes(t.sizes().begin(), t.sizes().end());
  if (sizes.empty()) sizes.push_back(1);
  cv::Mat out(static_cast<int>(sizes.size()), sizes.data(), CV_32F);
  std::copy(t.data_ptr<float>(), t.data_ptr<float>() + t.numel(), out.ptr<float>());
  return out;
}

}  // namespace

TorchSession::TorchSession(const std::string& path, ModelSpec spec, int threads)
    : InferenceSession(path, std::move(spec)), threads_(threads), module_(std::make_unique<Module>()) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path_, ec))
    throw std::runtime_error("model file not found: " + path_ +
                             " \u2014 export it with tools/export_onnx.py (which writes it beside the ONNX graph) or, "
                             "for a trained model folder, tools/export_torchscript.py (see docs/models.md)");
  torch::jit::ExtraFilesMap extra{{kInterfaceFile, ""}};
  try {
    module_->module = torch::jit::load(path_, c10::nullopt, extra);
  } catch (const c10::Error& e) {
    throw std::runtime_error(path_ + ": libtorch cannot load it as TorchScript (" + e.what_without_backtrace() + ")");
  }
  if (extra[kInterfaceFile].empty())
    throw std::runtime_error(path_ + ": not a SaferPath TorchScript file (no " + std::string(kInterfaceFile) +
                             "); export it with tools/export_torchscript.py");
  std::vector<TensorDecl> declared_inputs, declared_outputs;
  try {
    const nlohmann::json doc = nlohmann::json::parse(extra[kInterfaceFile]);
    declared_inputs = tensors_of(doc.at("inputs"));
    declared_outputs = tensors_of(doc.at("outputs"));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path_ + ": malformed " + std::string(kInterfaceFile) + " (" + e.what() + ")");
  }
  input_position_ = positions(path_, "inputs", spec_.inputs, declared_inputs, true);
  output_position_ = positions(path_, "outputs", spec_.outputs, declared_outputs, false);
  module_->module.eval();
  set_blas_threads(threads_);
  inputs_.assign(spec_.inputs.size(), cv::Mat());
  for (std::size_t i = 0; i < spec_.inputs.size(); ++i) set_input(i, zero_blob(spec_.inputs[i].shape));
  try {
    // TorchScript's profiling executor records the first runs and optimises the graph after
    // them: the dry forward and the warm-up runs keep that cost out of the first frames.
    for (int run = 0; run < 1 + kWarmUpRuns; ++run) forward();
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + " (dry forward at load on zero inputs)");
  }
  for (std::size_t i = 0; i < spec_.outputs.size(); ++i) {
    TensorDecl& want = spec_.outputs[i];
    const std::vector<std::int64_t> found = shape_of(outputs_[i]);
    if (!shape_matches(want.shape, found))
      throw std::runtime_error(path_ + ": output " + want.name + ": expected shape " + describe(want) +
                               "; the network computes " + describe(TensorDecl{want.name, found}));
    want.shape = found;
  }
}

TorchSession::~TorchSession() = default;

void TorchSession::set_input(std::size_t index, const cv::Mat& blob) {
  const TensorDecl& want = spec_.inputs.at(index);
  if (blob.type() != CV_32F) throw std::invalid_argument(path_ + ": input " + want.name + " must be CV_32F");
  const std::vector<std::int64_t> have = shape_of(blob);
  if (have != want.shape && (element_count(have) != element_count(want.shape) || !blob.isContinuous()))
    throw std::invalid_argument(path_ + ": input " + want.name + ": expected " + describe(want) + ", given " +
                                describe(TensorDecl{want.name, have}));
  inputs_[index] = blob.clone();  // clone() is continuous
}

const std::vector<cv::Mat>& TorchSession::forward() {
  std::vector<torch::jit::IValue> arguments(inputs_.size());
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    cv::Mat& in = inputs_[i];
    if (in.empty()) throw std::runtime_error(path_ + ": input " + spec_.inputs[i].name + " was not set");
    // A view of the session's own copy: the tensor lives no longer than this call.
    arguments[input_position_[i]] = torch::from_blob(in.ptr<float>(), spec_.inputs[i].shape, at::kFloat);
  }
  if (at::get_num_threads() != threads_) at::set_num_threads(threads_);
  std::vector<at::Tensor> returned;
  try {
    c10::InferenceMode inference;  // the outputs are inference tensors: read them in its scope
    const torch::jit::IValue result = module_->module.forward(arguments);
    if (result.isTensor()) {
      returned.push_back(result.toTensor());
    } else if (result.isTuple()) {
      for (const torch::jit::IValue& v : result.toTupleRef().elements()) {
        if (!v.isTensor()) throw std::runtime_error(path_ + ": the network returns a non-tensor value");
        returned.push_back(v.toTensor());
      }
    } else {
      throw std::runtime_error(path_ + ": the network returns neither a tensor nor a tuple of tensors");
    }
    if (returned.size() != spec_.outputs.size())
      throw std::runtime_error(path_ + ": forward returned " + std::to_string(returned.size()) + " outputs, expected " +
                               std::to_string(spec_.outputs.size()));
    outputs_.resize(spec_.outputs.size());
    for (std::size_t i = 0; i < spec_.outputs.size(); ++i) outputs_[i] = to_blob(returned[output_position_[i]]);
  } catch (const c10::Error& e) {
    throw std::runtime_error(path_ + ": forward failed in libtorch: " + e.what_without_backtrace());
  }
  return outputs_;
}

}  // namespace saferpath::models
