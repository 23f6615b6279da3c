#include "smoothed_score_field.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace saferpath::refiner {
namespace {

constexpr int kNodes = 3;
const double kNode[kNodes] = {0.0, 1.7320508075688772, -1.7320508075688772};  // sqrt(3)
const double kWeight[kNodes] = {2.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0};

// The 9 stencil points of every point, point-major.
std::vector<Point2> stencil(const Point2* points, std::size_t count, double sigma) {
  std::vector<Point2> out(count * kNodes * kNodes);
  for (std::size_t i = 0; i < count; ++i)
    for (int a = 0; a < kNodes; ++a)
      for (int b = 0; b < kNodes; ++b)
        out[(i * kNodes + a) * kNodes + b] = {points[i].x + sigma * kNode[a], points[i].y + sigma * kNode[b]};
  return out;
}

}  // namespace

SmoothedScoreField::SmoothedScoreField(const ScoreField& base, double sigma) : base_(base), sigma_(sigma) {
  if (!(sigma > 0.0) || !std::isfinite(sigma)) throw std::invalid_argument("SmoothedScoreField: sigma must be > 0");
}

void SmoothedScoreField::score(const Point2* points, std::size_t count, double* scores) const {
  const std::vector<Point2> at = stencil(points, count, sigma_);
  std::vector<double> s(at.size());
  base_.score(at.data(), at.size(), s.data());
  for (std::size_t i = 0; i < count; ++i) {
    double sum = 0.0;
    for (int a = 0; a < kNodes; ++a)
      for (int b = 0; b < kNodes; ++b) sum += kWeight[a] * kWeight[b] * s[(i * kNodes + a) * kNodes + b];
    scores[i] = is_finite(points[i]) ? sum : 1.0;
  }
}

void SmoothedScoreField::score_with_gradient(const Point2* points, std::size_t count, double* scores,
                                             Point2* gradients) const {
  const std::vector<Point2> at = stencil(points, count, sigma_);
  std::vector<double> s(at.size());
  std::vector<Point2> g(at.size());
  base_.score_with_gradient(at.data(), at.size(), s.data(), g.data());
  for (std::size_t i = 0; i < count; ++i) {
    double sum = 0.0;
    Point2 grad{0.0, 0.0};
    for (int a = 0; a < kNodes; ++a)
      for (int b = 0; b < kNodes; ++b) {
        const std::size_t k = (i * kNodes + a) * kNodes + b;
        const double w = kWeight[a] * kWeight[b];
        sum += w * s[k];
        grad = {grad.x + w * g[k].x, grad.y + w * g[k].y};
      }
    const bool finite = is_finite(points[i]);
    scores[i] = finite ? sum : 1.0;
    gradients[i] = finite ? grad : Point2{0.0, 0.0};
  }
}

std::string SmoothedScoreField::describe() const {
  return base_.describe() + ", Gaussian-smoothed (sigma " + std::to_string(sigma_) + " m)";
}

}  // namespace saferpath::refiner
