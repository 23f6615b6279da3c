// SmoothedScoreField: Gaussian smoothing by the 3-point Gauss-Hermite rule, with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic_fields.h"
#include "smoothed_score_field.h"

namespace saferpath {
namespace {

// S(x, y) = c + a x + b y + q x^2, with the exact gradient (no clipping in the region used).
class Polynomial final : public ScoreField {
 public:
  void score(const Point2* p, std::size_t n, double* s) const override {
    for (std::size_t i = 0; i < n; ++i) s[i] = value(p[i]);
  }
  void score_with_gradient(const Point2* p, std::size_t n, double* s, Point2* g) const override {
    for (std::size_t i = 0; i < n; ++i) {
      s[i] = value(p[i]);
      g[i] = {kA + 2 * kQ * p[i].x, kB};
    }
  }
  bool is_observed(Point2) const override { return true; }
  std::string describe() const override { return "polynomial"; }
  static constexpr double kC = -0.2, kA = 0.1, kB = -0.05, kQ = 0.3;

 private:
  static double value(Point2 p) { return kC + kA * p.x + kB * p.y + kQ * p.x * p.x; }
};

TEST(SmoothedScoreField, GaussianExpectationIsExactForLowDegreePolynomials) {
  // E[S(p + sigma e)] = S(p) + q sigma^2 for this quadratic; its gradient is S's gradient.
  const Polynomial base;
  const double sigma = 0.2;
  const refiner::SmoothedScoreField smooth(base, sigma);
  for (const Point2 p : {Point2{0.0, 0.0}, Point2{0.5, -0.3}, Point2{-0.4, 0.8}}) {
    const double expected = Polynomial::kC + Polynomial::kA * p.x + Polynomial::kB * p.y +
                            Polynomial::kQ * (p.x * p.x + sigma * sigma);
    EXPECT_NEAR(smooth.score(p), expected, 1e-15);
    double s = 0;
    Point2 g;
    smooth.score_with_gradient(&p, 1, &s, &g);
    EXPECT_NEAR(s, expected, 1e-15);
    EXPECT_NEAR(g.x, Polynomial::kA + 2 * Polynomial::kQ * p.x, 1e-15);
    EXPECT_NEAR(g.y, Polynomial::kB, 1e-15);
  }
}

TEST(SmoothedScoreField, GivesAGradientOnAPlateauNearAnEdgeOnly) {
  // Obstacle where y < 0, score clamp(-y / 0.05, -1, 1): flat beyond 5 cm from the edge. At
  // y = 0.2 the base field has no gradient; smoothed with sigma = 0.115 (nodes sqrt(3) sigma =
  // 0.199 m out, so one row of nodes lies on the slope at y = 0.0008) it has one: weight 1/6
  // times the slope -20 /m, pointing away from the obstacle. At y = 1 neither has.
  const test::HalfPlaneField base(0.0, 0.05);
  const refiner::SmoothedScoreField smooth(base, 0.115);
  const Point2 near_edge{1.0, 0.2}, far{1.0, 1.0};
  double s = 0;
  Point2 g;
  base.score_with_gradient(&near_edge, 1, &s, &g);
  EXPECT_EQ(s, -1.0);
  EXPECT_NEAR(g.y, 0.0, 1e-9);
  smooth.score_with_gradient(&near_edge, 1, &s, &g);
  EXPECT_GT(s, -1.0);
  EXPECT_LE(s, 1.0);
  EXPECT_NEAR(g.y, -20.0 / 6.0, 1e-9);
  EXPECT_NEAR(s, 5.0 / 6.0 * -1.0 + 1.0 / 6.0 * -(0.2 - std::sqrt(3.0) * 0.115) / 0.05, 1e-12);
  smooth.score_with_gradient(&far, 1, &s, &g);
  EXPECT_NEAR(s, -1.0, 1e-15);  // the weights sum to 1 up to rounding
  EXPECT_EQ(g.y, 0.0);
  // Non-finite points score +1; the batch and the single look-ups agree.
  EXPECT_EQ(smooth.score(Point2{NAN, 0.0}), 1.0);
  const Point2 both[2] = {near_edge, far};
  double batch[2];
  smooth.score(both, 2, batch);
  EXPECT_EQ(batch[0], smooth.score(near_edge));
  EXPECT_THROW(refiner::SmoothedScoreField(base, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace saferpath
