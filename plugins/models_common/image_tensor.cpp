#include "image_tensor.h"

#include <array>
#include <cstring>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace saferpath::models {
namespace {

constexpr std::array<float, 3> kMean{0.485f, 0.456f, 0.406f};
constexpr std::array<float, 3> kStd{0.229f, 0.224f, 0.225f};

}  // namespace

cv::Mat image_planes(const cv::Mat& rgb, cv::Size size, Resize resize) {
  if (rgb.empty() || rgb.type() != CV_8UC3)
    throw std::invalid_argument("model input image must be a non-empty CV_8UC3 RGB image");
  cv::Mat unit;  // CV_32FC3 in [0, 1], network size
  if (resize == Resize::kArea) {
    cv::Mat small;
    if (rgb.size() == size) {
      small = rgb;
    } else {
      cv::resize(rgb, small, size, 0, 0, cv::INTER_AREA);
    }
    small.convertTo(unit, CV_32F, 1.0 / 255.0);
  } else {
    cv::Mat full;
    rgb.convertTo(full, CV_32F, 1.0 / 255.0);
    if (rgb.size() == size) {
      unit = full;
    } else {
      cv::resize(full, unit, size, 0, 0, cv::INTER_CUBIC);
    }
  }
  std::array<cv::Mat, 3> channels;
  cv::split(unit, channels.data());
  cv::Mat planes(3 * size.height, size.width, CV_32F);
  for (int c = 0; c < 3; ++c) {
    cv::Mat plane = planes.rowRange(c * size.height, (c + 1) * size.height);
    channels[static_cast<std::size_t>(c)].convertTo(
        plane, CV_32F, 1.0 / kStd[static_cast<std::size_t>(c)],
        -kMean[static_cast<std::size_t>(c)] / kStd[static_cast<std::size_t>(c)]);
  }
  return planes;
}

cv::Mat stack_planes(const std::vector<cv::Mat>& planes) {
  if (planes.empty()) throw std::invalid_argument("stack_planes: no images");
  const int rows = planes[0].rows, cols = planes[0].cols;
  if (rows % 3 != 0) throw std::invalid_argument("stack_planes: not a 3-channel planar tensor");
  const int sizes[4] = {1, 3 * static_cast<int>(planes.size()), rows / 3, cols};
  cv::Mat blob(4, sizes, CV_32F);
  auto* out = blob.ptr<float>();
  const std::size_t per_image = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const cv::Mat& p = planes[i];
    if (p.rows != rows || p.cols != cols || p.type() != CV_32F || !p.isContinuous())
      throw std::invalid_argument("stack_planes: images of different sizes");
    std::memcpy(out + i * per_image, p.ptr<float>(), per_image * sizeof(float));
  }
  return blob;
}

}  // namespace saferpath::models
