#include "saferpath/score_field.h"

#include <sstream>
#include <vector>

namespace saferpath {

ScoreField::~ScoreField() = default;

double ScoreField::score(Point2 point) const {
  double value = 0.0;
  score(&point, 1, &value);
  return value;
}

void ScoreField::observed(const Point2* points, std::size_t count, unsigned char* flags) const {
  for (std::size_t i = 0; i < count; ++i) flags[i] = is_observed(points[i]) ? 1 : 0;
}

void ScoreField::score_with_gradient(const Point2* points, std::size_t count, double* scores,
                                     Point2* gradients) const {
  score(points, count, scores);
  const double h = gradient_step();
  std::vector<Point2> probes(4 * count);
  for (std::size_t i = 0; i < count; ++i) {
    probes[4 * i + 0] = {points[i].x + h, points[i].y};
    probes[4 * i + 1] = {points[i].x - h, points[i].y};
    probes[4 * i + 2] = {points[i].x, points[i].y + h};
    probes[4 * i + 3] = {points[i].x, points[i].y - h};
  }
  std::vector<double> values(probes.size());
  score(probes.data(), probes.size(), values.data());
  for (std::size_t i = 0; i < count; ++i)
    gradients[i] = {(values[4 * i] - values[4 * i + 1]) / (2 * h),
                    (values[4 * i + 2] - values[4 * i + 3]) / (2 * h)};
}

void UniformScoreField::observed(const Point2*, std::size_t count, unsigned char* flags) const {
  for (std::size_t i = 0; i < count; ++i) flags[i] = 1;
}

void UniformScoreField::score(const Point2* points, std::size_t count, double* scores) const {
  for (std::size_t i = 0; i < count; ++i) scores[i] = is_finite(points[i]) ? value_ : 1.0;
}

void UniformScoreField::score_with_gradient(const Point2* points, std::size_t count, double* scores,
                                            Point2* gradients) const {
  score(points, count, scores);
  for (std::size_t i = 0; i < count; ++i) gradients[i] = {0.0, 0.0};
}

std::string UniformScoreField::describe() const {
  std::ostringstream out;
  out << "uniform " << value_;
  return out.str();
}

}  // namespace saferpath
