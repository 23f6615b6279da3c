#include "onnx_graph_info.h"

#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace saferpath::models {
namespace {

// Protobuf wire types.
constexpr int kVarint = 0, kFixed64 = 1, kLengthDelimited = 2, kFixed32 = 5;

// ONNX field numbers (onnx/onnx.proto).
constexpr std::uint64_t kModelGraph = 7;
constexpr std::uint64_t kGraphInitializer = 5, kGraphInput = 11, kGraphOutput = 12;
constexpr std::uint64_t kTensorName = 8;
constexpr std::uint64_t kValueInfoName = 1, kValueInfoType = 2;
constexpr std::uint64_t kTypeTensor = 1, kTensorTypeShape = 2, kShapeDim = 1, kDimValue = 1;

[[noreturn]] void malformed(const char* what) {
  throw std::runtime_error(std::string("not an ONNX model (malformed protobuf: ") + what + ")");
}

// A read cursor over one protobuf message.
class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  bool done() const { return pos_ >= bytes_.size(); }

  std::uint64_t varint() {
    std::uint64_t value = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      if (done()) malformed("truncated varint");
      const auto byte = static_cast<unsigned char>(bytes_[pos_++]);
      value |= static_cast<std::uint64_t>(byte & 0x7f) << shift;
      if ((byte & 0x80) == 0) return value;
    }
    malformed("varint longer than 10 bytes");
  }

  // Reads a field key; returns false at the end of the message.
  bool next(std::uint64_t& field, int& wire_type) {
    if (done()) return false;
    const std::uint64_t key = varint();
    field = key >> 3;
    wire_type = static_cast<int>(key & 7);
    if (field == 0) malformed("field number 0");
    return true;
  }

  std::string_view bytes() {
    const std::uint64_t n = varint();
    if (n > bytes_.size() - pos_) malformed("length past the end of the data");
    const std::string_view out = bytes_.substr(pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return out;
  }

  void skip(int wire_type) {
    switch (wire_type) {
      case kVarint:
        varint();
        return;
      case kFixed64:
        advance(8);
        return;
      case kLengthDelimited:
        bytes();
        return;
      case kFixed32:
        advance(4);
        return;
      default:
        malformed("unsupported wire type");
    }
  }

 private:
  void advance(std::size_t n) {
    if (n > bytes_.size() - pos_) malformed("fixed-size field past the end of the data");
    pos_ += n;
  }
  std::string_view bytes_;
  std::size_t pos_ = 0;
};

std::vector<std::int64_t> read_shape(std::string_view shape_bytes) {
  std::vector<std::int64_t> shape;
  Reader shape_reader(shape_bytes);
  std::uint64_t field;
  int type;
  while (shape_reader.next(field, type)) {
    if (field != kShapeDim || type != kLengthDelimited) {
      shape_reader.skip(type);
      continue;
    }
    std::int64_t value = -1;  // dim_param (symbolic) or absent
    Reader dim(shape_reader.bytes());
    while (dim.next(field, type)) {
      if (field == kDimValue && type == kVarint) {
        value = static_cast<std::int64_t>(dim.varint());
      } else {
        dim.skip(type);
      }
    }
    shape.push_back(value);
  }
  return shape;
}

TensorDecl read_value_info(std::string_view value_info) {
  TensorDecl out;
  Reader r(value_info);
  std::uint64_t field;
  int type;
  while (r.next(field, type)) {
    if (field == kValueInfoName && type == kLengthDelimited) {
      out.name = std::string(r.bytes());
    } else if (field == kValueInfoType && type == kLengthDelimited) {
      Reader t(r.bytes());
      while (t.next(field, type)) {
        if (field != kTypeTensor || type != kLengthDelimited) {
          t.skip(type);
          continue;
        }
        Reader tensor(t.bytes());
        while (tensor.next(field, type)) {
          if (field == kTensorTypeShape && type == kLengthDelimited) {
            out.shape = read_shape(tensor.bytes());
          } else {
            tensor.skip(type);
          }
        }
      }
    } else {
      r.skip(type);
    }
  }
  return out;
}

std::string tensor_name(std::string_view tensor_proto) {
  Reader r(tensor_proto);
  std::uint64_t field;
  int type;
  while (r.next(field, type)) {
    if (field == kTensorName && type == kLengthDelimited) return std::string(r.bytes());
    r.skip(type);
  }
  return {};
}

}  // namespace

std::string describe(const TensorDecl& tensor) {
  std::ostringstream out;
  out << tensor.name << " [";
  for (std::size_t i = 0; i < tensor.shape.size(); ++i) {
    if (i > 0) out << ",";
    if (tensor.shape[i] < 0) {
      out << "?";
    } else {
      out << tensor.shape[i];
    }
  }
  out << "]";
  return out.str();
}

std::string describe(const std::vector<TensorDecl>& tensors) {
  if (tensors.empty()) return "none";
  std::string out;
  for (const TensorDecl& t : tensors) out += (out.empty() ? "" : ", ") + describe(t);
  return out;
}

GraphInterface read_graph_interface(const std::string& bytes) {
  Reader model(bytes);
  std::uint64_t field;
  int type;
  std::string_view graph;
  bool has_graph = false;
  while (model.next(field, type)) {
    if (field == kModelGraph && type == kLengthDelimited) {
      graph = model.bytes();
      has_graph = true;
    } else {
      model.skip(type);
    }
  }
  if (!has_graph) throw std::runtime_error("not an ONNX model (no graph in the file)");

  GraphInterface out;
  std::vector<TensorDecl> declared_inputs;
  std::set<std::string> initializers;
  Reader g(graph);
  while (g.next(field, type)) {
    if (type != kLengthDelimited) {
      g.skip(type);
    } else if (field == kGraphInput) {
      declared_inputs.push_back(read_value_info(g.bytes()));
    } else if (field == kGraphOutput) {
      out.outputs.push_back(read_value_info(g.bytes()));
    } else if (field == kGraphInitializer) {
      initializers.insert(tensor_name(g.bytes()));
    } else {
      g.skip(type);
    }
  }
  for (TensorDecl& t : declared_inputs)
    if (!initializers.count(t.name)) out.inputs.push_back(std::move(t));
  if (out.inputs.empty() && out.outputs.empty())
    throw std::runtime_error("not an ONNX model (the graph declares no inputs and no outputs)");
  return out;
}

}  // namespace saferpath::models
