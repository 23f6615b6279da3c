#pragma once
// Camera images to network input tensors: the preprocessing the navigation and depth models
// were trained with (docs/models.md, "Preprocessing").

#include <vector>

#include <opencv2/core/mat.hpp>

namespace saferpath::models {

// How an image is resized to the network's input size.
enum class Resize {
  kArea,   // cv::INTER_AREA on the 8-bit image (the navigation models; upstream uses PIL bicubic)
  kCubic,  // cv::INTER_CUBIC on the image in [0, 1] (Depth-Anything-V2, as upstream)
};

// One image as a normalised planar tensor: `rgb` (CV_8UC3, RGB order, any size) resized to
// `size` (width x height) by `resize`, scaled to [0, 1], normalised per channel with the
// ImageNet mean (0.485, 0.456, 0.406) and std (0.229, 0.224, 0.225), and laid out channel by
// channel: CV_32FC1 of 3*height rows and width columns (R plane, G plane, B plane).
// Throws std::invalid_argument when `rgb` is empty or not CV_8UC3.
cv::Mat image_planes(const cv::Mat& rgb, cv::Size size, Resize resize);

// A [1, C, H, W] CV_32F blob of planar tensors stacked along channels in the given order (for
// the context stack: oldest first). Every entry is an image_planes() result of the same size.
cv::Mat stack_planes(const std::vector<cv::Mat>& planes);

}  // namespace saferpath::models
