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

// Keeps the last `context * stride + 1` preprocessed frames and hands out every `stride`-th of
// them: the current frame and the `context` frames `stride`, 2·`stride`, ... frames before it,
// oldest first. stride = 1 is upstream's deployment queue (consecutive camera frames); a
// model trained with waypoint_spacing k on data recorded at the pipeline's frame rate needs
// stride k (its context frames were k frames apart).
//
// push() takes an observation. When it carries at least `context * stride` earlier frames in
// Observation::history, the context is taken from there (the last of them, then the current
// frame) and replaces whatever was queued. Otherwise the current frame is appended to the frames
// of earlier push() calls (the frames this model has seen, one per pipeline frame), dropping the
// oldest beyond context * stride + 1. ready() is true once that many frames are queued; until
// then a model reports kNoGuidance.
//
// Not thread-safe; one queue per model instance.
class ContextQueue {
 public:
  // `preprocess` turns an RGB frame (CV_8UC3) into the model's planar tensor; stride >= 1.
  ContextQueue(std::size_t context, std::function<cv::Mat(const cv::Mat&)> preprocess, std::size_t stride = 1);

  void push(const Observation& observation);
  bool ready() const { return frames_.size() == capacity(); }
  std::size_t size() const { return frames_.size(); }
  // Frames kept: context * stride + 1.
  std::size_t capacity() const { return context_ * stride_ + 1; }
  // The model's context + 1 tensors, oldest first (when ready()).
  std::vector<cv::Mat> frames() const;
  void clear() { frames_.clear(); }

 private:
  std::size_t context_;
  std::size_t stride_;
  std::function<cv::Mat(const cv::Mat&)> preprocess_;
  std::deque<cv::Mat> frames_;
};

}  // namespace saferpath::models
