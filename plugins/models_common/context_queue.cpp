#include "context_queue.h"

#include <algorithm>

namespace saferpath::models {

ContextQueue::ContextQueue(std::size_t context, std::function<cv::Mat(const cv::Mat&)> preprocess, std::size_t stride)
    : context_(context), stride_(std::max<std::size_t>(1, stride)), preprocess_(std::move(preprocess)) {}

void ContextQueue::push(const Observation& observation) {
  const std::size_t earlier = capacity() - 1;
  if (observation.history.size() >= earlier) {
    frames_.clear();
    for (std::size_t i = observation.history.size() - earlier; i < observation.history.size(); ++i)
      frames_.push_back(preprocess_(observation.history[i]));
  }
  frames_.push_back(preprocess_(observation.rgb));
  while (frames_.size() > capacity()) frames_.pop_front();
}

std::vector<cv::Mat> ContextQueue::frames() const {
  std::vector<cv::Mat> out;
  for (std::size_t i = 0; i < frames_.size(); i += stride_) out.push_back(frames_[i]);
  return out;
}

}  // namespace saferpath::models
