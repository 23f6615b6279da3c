#include "onnx_session.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include <opencv2/core.hpp>

namespace saferpath::models {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// OpenCV represents a 1-D tensor [n] as a 2-D [n, 1] matrix, and may report a [1, n] tensor
// without its leading 1: shapes are compared once the size-1 dimensions are dropped.
std::vector<std::int64_t> without_ones(const std::vector<std::int64_t>& shape) {
  std::vector<std::int64_t> out;
  for (std::int64_t d : shape)
    if (d != 1) out.push_back(d);
  return out;
}

std::string names_of(const std::vector<TensorDecl>& tensors) {
  std::string out;
  for (const TensorDecl& t : tensors) out += (out.empty() ? "" : ", ") + t.name;
  return out.empty() ? "none" : out;
}

}  // namespace

OnnxSession::OnnxSession(const std::string& path, ModelSpec spec) : InferenceSession(path, std::move(spec)) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path_, ec)) throw std::runtime_error(model_not_found_message(path_));
  const std::string bytes = read_file(path_);
  GraphInterface declared;
  try {
    declared = read_graph_interface(bytes);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path_ + ": " + e.what() + "; expected an ONNX file exported by tools/export_onnx.py");
  }
  check_declared(declared);
  try {
    net_ = cv::dnn::readNetFromONNX(bytes.data(), bytes.size());
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path_ + ": OpenCV DNN cannot import it (" + e.what() +
                             "); export it with tools/export_onnx.py, which applies the rewrites OpenCV 4.6 needs");
  }
  if (net_.empty()) throw std::runtime_error(path_ + ": OpenCV DNN imported an empty network");
  net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  for (const TensorDecl& o : spec_.outputs) output_names_.push_back(o.name);
  input_set_.assign(spec_.inputs.size(), false);
  dry_forward();
}

void OnnxSession::check_declared(const GraphInterface& declared) {
  // Names first (as sets, in spec order in the message), then the input shapes.
  const auto same_names = [](const std::vector<TensorDecl>& want, const std::vector<TensorDecl>& have) {
    if (want.size() != have.size()) return false;
    for (const TensorDecl& w : want) {
      bool found = false;
      for (const TensorDecl& h : have) found = found || h.name == w.name;
      if (!found) return false;
    }
    return true;
  };
  if (!same_names(spec_.inputs, declared.inputs))
    throw std::runtime_error(path_ + ": inputs: expected " + describe(spec_.inputs) + "; found " +
                             describe(declared.inputs));
  if (!same_names(spec_.outputs, declared.outputs))
    throw std::runtime_error(path_ + ": outputs: expected " + names_of(spec_.outputs) + "; found " +
                             names_of(declared.outputs));
  for (TensorDecl& want : spec_.inputs) {
    for (const TensorDecl& have : declared.inputs) {
      if (have.name != want.name) continue;
      if (!shape_matches(want.shape, have.shape))
        throw std::runtime_error(path_ + ": input " + want.name + ": expected shape " + describe(want) + "; found " +
                                 describe(have));
      for (std::int64_t d : have.shape)
        if (d < 0)
          throw std::runtime_error(path_ + ": input " + describe(have) +
                                   " has a symbolic dimension; OpenCV DNN needs fixed shapes (re-export it)");
      want.shape = have.shape;
    }
  }
}

void OnnxSession::dry_forward() {
  for (std::size_t i = 0; i < spec_.inputs.size(); ++i) set_input(i, zero_blob(spec_.inputs[i].shape));
  try {
    forward();
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + " (dry forward at load on zero inputs)");
  }
  for (std::size_t i = 0; i < spec_.outputs.size(); ++i) {
    TensorDecl& want = spec_.outputs[i];
    const std::vector<std::int64_t> found = shape_of(outputs_[i]);
    std::vector<std::int64_t> resolved = want.shape;
    bool ok = false;
    if (shape_matches(want.shape, found)) {
      ok = true;
      resolved = found;
    } else {
      // Compare without size-1 dimensions, wildcards resolved in order.
      const std::vector<std::int64_t> f = without_ones(found);
      std::size_t k = 0;
      ok = true;
      for (std::int64_t& d : resolved) {
        if (d == 1) continue;
        if (k >= f.size() || (d >= 0 && d != f[k])) {
          ok = false;
          break;
        }
        d = f[k++];
      }
      ok = ok && k == f.size();
    }
    if (!ok) {
      TensorDecl have{want.name, found};
      throw std::runtime_error(path_ + ": output " + want.name + ": expected shape " + describe(want) +
                               "; the network computes " + describe(have));
    }
    want.shape = resolved;
  }
}

void OnnxSession::set_input(std::size_t index, const cv::Mat& blob) {
  const TensorDecl& want = spec_.inputs.at(index);
  if (blob.type() != CV_32F) throw std::invalid_argument(path_ + ": input " + want.name + " must be CV_32F");
  cv::Mat b = blob;
  const std::vector<std::int64_t> have = shape_of(blob);
  if (have != want.shape) {
    if (element_count(have) != element_count(want.shape) || !blob.isContinuous()) {
      TensorDecl got{want.name, have};
      throw std::invalid_argument(path_ + ": input " + want.name + ": expected " + describe(want) + ", given " +
                                  describe(got));
    }
    std::vector<int> sizes(want.shape.begin(), want.shape.end());
    b = blob.reshape(1, static_cast<int>(sizes.size()), sizes.data());
  }
  net_.setInput(b, want.name);
  input_set_[index] = true;
}

const std::vector<cv::Mat>& OnnxSession::forward() {
  for (std::size_t i = 0; i < input_set_.size(); ++i)
    if (!input_set_[i]) throw std::runtime_error(path_ + ": input " + spec_.inputs[i].name + " was not set");
  try {
    net_.forward(outputs_, output_names_);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path_ + ": forward failed in OpenCV DNN: " + e.what());
  }
  if (outputs_.size() != output_names_.size())
    throw std::runtime_error(path_ + ": forward returned " + std::to_string(outputs_.size()) + " outputs, expected " +
                             std::to_string(output_names_.size()));
  for (cv::Mat& o : outputs_)
    if (o.type() != CV_32F) throw std::runtime_error(path_ + ": an output is not float32");
  return outputs_;
}

}  // namespace saferpath::models
