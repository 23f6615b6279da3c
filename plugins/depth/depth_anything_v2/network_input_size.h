#pragma once
// The image size Depth-Anything-V2 runs at for a given frame (upstream infer_image's Resize:
// keep_aspect_ratio, resize_method "lower_bound", ensure_multiple_of 14).

#include <opencv2/core/types.hpp>

namespace saferpath::depth {

// For a frame of `frame` size and a target side `input_size` (a multiple of `multiple`):
// scale = max(input_size / height, input_size / width) (the image covers the target square),
// then each side becomes round(scale * side / multiple) * multiple with numpy's round (half to
// even), or the next multiple up when that falls below input_size. Returns width x height.
// Throws std::invalid_argument for an empty frame or a non-positive size or multiple.
cv::Size network_input_size(cv::Size frame, int input_size, int multiple = 14);

}  // namespace saferpath::depth
