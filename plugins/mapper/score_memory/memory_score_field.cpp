#include "memory_score_field.h"

#include <cmath>

namespace saferpath::memory {

MemoryScoreField::MemoryScoreField(std::shared_ptr<const ScoreField> current, const Pose2& capture,
                                   std::vector<PastField> past)
    : current_(std::move(current)) {
  for (PastField& p : past)
    if (p.field != nullptr) past_.push_back({std::move(p.field), p.capture.inverse().compose(capture)});
}

int MemoryScoreField::source(Point2 point) const {
  if (!is_finite(point) || current_->is_observed(point)) return -1;
  for (std::size_t k = 0; k < past_.size(); ++k)
    if (past_[k].field->is_observed(in_past(k, point))) return static_cast<int>(k);
  return -1;
}

void MemoryScoreField::score(const Point2* points, std::size_t count, double* scores) const {
  current_->score(points, count, scores);  // batched; most points are in view
  if (past_.empty()) return;
  for (std::size_t i = 0; i < count; ++i) {
    const int k = source(points[i]);
    if (k >= 0) scores[i] = past_[static_cast<std::size_t>(k)].field->score(in_past(static_cast<std::size_t>(k), points[i]));
  }
}

void MemoryScoreField::score_with_gradient(const Point2* points, std::size_t count, double* scores,
                                           Point2* gradients) const {
  current_->score_with_gradient(points, count, scores, gradients);
  if (past_.empty()) return;
  for (std::size_t i = 0; i < count; ++i) {
    const int k = source(points[i]);
    if (k < 0) continue;
    const Remembered& r = past_[static_cast<std::size_t>(k)];
    const Point2 q = in_past(static_cast<std::size_t>(k), points[i]);
    Point2 g;
    r.field->score_with_gradient(&q, 1, &scores[i], &g);
    // q = R p + t  =>  d s / d p = Rᵀ ∇s(q).
    const double c = std::cos(r.from_current.theta), s = std::sin(r.from_current.theta);
    gradients[i] = {c * g.x + s * g.y, -s * g.x + c * g.y};
  }
}

bool MemoryScoreField::is_observed(Point2 point) const {
  if (current_->is_observed(point)) return true;
  for (std::size_t k = 0; k < past_.size(); ++k)
    if (past_[k].field->is_observed(in_past(k, point))) return true;
  return false;
}

std::string MemoryScoreField::describe() const {
  return current_->describe() + " + memory of " + std::to_string(past_.size()) + " frame" + (past_.size() == 1 ? "" : "s");
}

}  // namespace saferpath::memory
