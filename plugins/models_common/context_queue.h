#pragma once
// The context of a navigation model: the current frame and the `context` frames before it,
// each already preprocessed to the model's input tensor.

#include <cstddef>
#include <deque>
#include <functional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "saferpath/observation.h"

namespace saferpath::models {

// Keeps the last `context + 1` preprocessed frames, oldest first.
//
// push() takes an observation. When it carries at least `context` earlier frames in
// Observation::history, the context is taken from there (the last `context` of them, then the
// current frame) and replaces whatever was queued. Otherwise the current frame is appended to
// the frames of earlier push() calls (the frames this model has seen, one per pipeline frame,
// as upstream's queue of camera frames), dropping the oldest beyond context + 1.
// ready() is true once context + 1 frames are queued; until then a model reports kNoGuidance.
//
// Not thread-safe; one queue per model instance.
class ContextQueue {
 public:
  // `preprocess` turns an RGB frame (CV_8UC3) into the model's planar tensor.
  ContextQueue(std::size_t context, std::function<cv::Mat(const cv::Mat&)> preprocess);

  void push(const Observation& observation);
  bool ready() const { return frames_.size() == context_ + 1; }
  std::size_t size() const { return frames_.size(); }
  std::size_t capacity() const { return context_ + 1; }
  // The queued tensors, oldest first (context + 1 of them when ready()).
  const std::deque<cv::Mat>& frames() const { return frames_; }
  void clear() { frames_.clear(); }

 private:
  std::size_t context_;
  std::function<cv::Mat(const cv::Mat&)> preprocess_;
  std::deque<cv::Mat> frames_;
};

}  // namespace saferpath::models
