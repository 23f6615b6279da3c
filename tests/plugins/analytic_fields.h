#pragma once
// Score fields with closed-form values, for refiner and supervisor tests.
#include <algorithm>
#include <cmath>
#include <string>

#include "saferpath/score_field.h"

namespace saferpath::test {

// Obstacle on one side of the line y = edge: score = clamp(side * (edge - y) / scale, -1, 1)
// (side = +1: obstacle where y < edge, i.e. on the right of the line).
class HalfPlaneField : public ScoreField {
 public:
  HalfPlaneField(double edge, double scale, double side = 1.0) : edge_(edge), scale_(scale), side_(side) {}
  void score(const Point2* p, std::size_t n, double* s) const override {
    for (std::size_t i = 0; i < n; ++i) s[i] = std::clamp(side_ * (edge_ - p[i].y) / scale_, -1.0, 1.0);
  }
  bool is_observed(Point2) const override { return true; }
  std::string describe() const override { return "half plane"; }

 private:
  double edge_, scale_, side_;
};

// Free inside |y| < half_width, obstacle outside: score = clamp((|y| - half_width) / scale, -1, 1).
class CorridorField : public ScoreField {
 public:
  CorridorField(double half_width, double scale) : half_width_(half_width), scale_(scale) {}
  void score(const Point2* p, std::size_t n, double* s) const override {
    for (std::size_t i = 0; i < n; ++i) s[i] = std::clamp((std::abs(p[i].y) - half_width_) / scale_, -1.0, 1.0);
  }
  bool is_observed(Point2) const override { return true; }
  std::string describe() const override { return "corridor"; }

 private:
  double half_width_, scale_;
};

// A disc obstacle: score = clamp((radius - |p - centre|) / scale, -1, 1).
class DiscField : public ScoreField {
 public:
  DiscField(Point2 centre, double radius, double scale) : centre_(centre), radius_(radius), scale_(scale) {}
  void score(const Point2* p, std::size_t n, double* s) const override {
    for (std::size_t i = 0; i < n; ++i) s[i] = std::clamp((radius_ - norm(p[i] - centre_)) / scale_, -1.0, 1.0);
  }
  bool is_observed(Point2) const override { return true; }
  std::string describe() const override { return "disc"; }

 private:
  Point2 centre_;
  double radius_, scale_;
};

}  // namespace saferpath::test
