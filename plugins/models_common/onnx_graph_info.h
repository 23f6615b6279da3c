#pragma once
// The declared interface (input and output tensors) of an ONNX file, read without OpenCV.
//
// OpenCV 4.6's DNN module exposes neither a network's input names nor their declared shapes,
// so the model loader reads them from the file itself: a walk over the few protobuf fields of
// ModelProto.graph that declare them (graph.input, graph.output, graph.initializer names).

#include <cstdint>
#include <string>
#include <vector>

namespace saferpath::models {

// One declared tensor: its name and its dimensions (-1 for a symbolic or unknown dimension).
struct TensorDecl {
  std::string name;
  std::vector<std::int64_t> shape;
};

// "obs_img [1,18,64,85]"; a -1 dimension prints as "?".
std::string describe(const TensorDecl& tensor);
// "obs_img [1,18,64,85], goal_img [1,3,64,85]" ("none" for an empty list).
std::string describe(const std::vector<TensorDecl>& tensors);

// The graph's inputs (initialisers excluded: old exporters list weights as inputs too) and
// outputs, in file order.
struct GraphInterface {
  std::vector<TensorDecl> inputs;
  std::vector<TensorDecl> outputs;
};

// Reads the interface from the bytes of an ONNX file. Throws std::runtime_error whose message
// starts "not an ONNX model" when the bytes are not a protobuf ModelProto with a graph.
GraphInterface read_graph_interface(const std::string& bytes);

}  // namespace saferpath::models
