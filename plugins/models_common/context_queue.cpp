#include "context_queue.h"

namespace saferpath::models {

ContextQueue::ContextQueue(std::size_t context, std::function<cv::Mat(const cv::Mat&)> preprocess)
    : context_(context), preprocess_(std::move(preprocess)) {}

void ContextQueue::push(const Observation& observation) {
  if (observation.history.size() >= context_) {
    frames_.clear();
    for (std::size_t i = observation.history.size() - context_; i < observation.history.size(); ++i)
      frames_.push_back(preprocess_(observation.history[i]));
  }
  frames_.push_back(preprocess_(observation.rgb));
  while (frames_.size() > context_ + 1) frames_.pop_front();
}

}  // namespace saferpath::models
