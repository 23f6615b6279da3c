#include "depth_anything_network.h"

#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "image_tensor.h"

namespace saferpath::depth {

DepthAnythingNetwork::DepthAnythingNetwork(const std::string& path, const models::BackendOptions& backend)
    : session_(models::open_session(path, models::ModelSpec{{{"image", {1, 3, -1, -1}}}, {{"depth", {1, -1, -1}}}},
                                    backend)) {
  const std::vector<std::int64_t>& shape = session_->input_shape(0);
  input_size_ = cv::Size(static_cast<int>(shape[3]), static_cast<int>(shape[2]));
  if (session_->output_shape(0) != std::vector<std::int64_t>{1, shape[2], shape[3]})
    throw std::runtime_error(
        session_->path() + ": output " + models::describe(models::TensorDecl{"depth", session_->output_shape(0)}) +
        " does not have the input's size " + std::to_string(shape[2]) + "x" + std::to_string(shape[3]));
}

cv::Mat DepthAnythingNetwork::infer_raw(const cv::Mat& rgb) {
  const cv::Mat planes = models::image_planes(rgb, input_size_, models::Resize::kCubic);
  session_->set_input(0, models::stack_planes({planes}));
  const cv::Mat& out = session_->forward()[0];
  return cv::Mat(input_size_.height, input_size_.width, CV_32F, const_cast<float*>(out.ptr<float>())).clone();
}

cv::Mat DepthAnythingNetwork::estimate(const cv::Mat& rgb) {
  const cv::Mat net = infer_raw(rgb);
  cv::Mat depth;
  cv::resize(net, depth, rgb.size(), 0, 0, cv::INTER_LINEAR);
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(depth, &lo, &hi);
  if (hi - lo > 0.0) {
    cv::subtract(depth, lo, depth);  // the minimum becomes exactly 0
    depth.convertTo(depth, CV_32F, 1.0 / (hi - lo));
    cv::min(depth, 1.0, depth);  // and rounding cannot leave [0, 1]
  } else {
    depth.setTo(0.0f);
  }
  return depth;
}

}  // namespace saferpath::depth
