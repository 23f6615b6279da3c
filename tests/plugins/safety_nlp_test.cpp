// The `ipopt` refiner's NLP: its exact first derivatives against central finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "ipopt_parameters.h"
#include "safety_nlp.h"
#include "saferpath/score_field.h"
#include "saferpath/trajectory.h"

namespace saferpath {
namespace {

// A smooth field with a closed-form gradient: S(x, y) = tanh(a (y0 - y) + b sin(c x)).
class SmoothField final : public ScoreField {
 public:
  void score(const Point2* p, std::size_t n, double* s) const override {
    for (std::size_t i = 0; i < n; ++i) s[i] = std::tanh(argument(p[i]));
  }
  void score_with_gradient(const Point2* p, std::size_t n, double* s, Point2* g) const override {
    for (std::size_t i = 0; i < n; ++i) {
      s[i] = std::tanh(argument(p[i]));
      const double d = 1.0 - s[i] * s[i];
      g[i] = {d * kB * kC * std::cos(kC * p[i].x), -d * kA};
    }
  }
  bool is_observed(Point2) const override { return true; }
  std::string describe() const override { return "smooth"; }

 private:
  static constexpr double kA = 2.0, kY0 = -0.4, kB = 0.3, kC = 2.5;
  static double argument(Point2 p) { return kA * (kY0 - p.y) + kB * std::sin(kC * p.x); }
};

Trajectory guidance() {
  std::vector<Point2> p;
  for (int k = 0; k < 7; ++k) p.push_back({0.25 * k, -0.05 * k * k});
  return Trajectory::from_points(p, 0.5, Frame::kRobot);
}

TEST(SafetyNlp, ExactDerivativesMatchCentralFiniteDifferences) {
  const SmoothField field;
  const Trajectory reference = guidance();
  refiner::SafetyNlpSettings settings = refiner::ipopt_defaults();
  settings.tube.width = 0.3;
  settings.tube.lateral_points = 3;
  settings.tube.interpolation = 2;
  settings.min_forward = 1.0;  // the forward-reach row too
  const std::size_t n = 2 * (reference.size() - 1);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> v(0.05, 0.3), w(-0.8, 0.8);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; i += 2) {
      x[i] = v(rng);
      x[i + 1] = w(rng);
    }
    refiner::SafetyNlp nlp(reference, field, settings, x);
    Ipopt::Index nn = 0, m = 0, nnz = 0, nnz_h = 0;
    Ipopt::TNLP::IndexStyleEnum style;
    ASSERT_TRUE(nlp.get_nlp_info(nn, m, nnz, nnz_h, style));
    ASSERT_EQ(static_cast<std::size_t>(nn), n);
    ASSERT_GT(m, 0);
    std::vector<double> grad(n), g(static_cast<std::size_t>(m)), jac(static_cast<std::size_t>(nnz));
    std::vector<Ipopt::Index> rows(static_cast<std::size_t>(nnz)), cols(static_cast<std::size_t>(nnz));
    ASSERT_TRUE(nlp.eval_jac_g(nn, x.data(), true, m, nnz, rows.data(), cols.data(), nullptr));
    ASSERT_TRUE(nlp.eval_grad_f(nn, x.data(), true, grad.data()));
    ASSERT_TRUE(nlp.eval_jac_g(nn, x.data(), false, m, nnz, nullptr, nullptr, jac.data()));
    // Central differences with a step where truncation (~h^2) and rounding (~eps/h) balance.
    const double h = 1e-6;
    std::vector<double> jac_fd(static_cast<std::size_t>(m) * n);
    for (std::size_t j = 0; j < n; ++j) {
      std::vector<double> plus = x, minus = x;
      plus[j] += h;
      minus[j] -= h;
      double f_plus = 0, f_minus = 0;
      std::vector<double> g_plus(static_cast<std::size_t>(m)), g_minus(static_cast<std::size_t>(m));
      ASSERT_TRUE(nlp.eval_f(nn, plus.data(), true, f_plus));
      ASSERT_TRUE(nlp.eval_g(nn, plus.data(), false, m, g_plus.data()));
      ASSERT_TRUE(nlp.eval_f(nn, minus.data(), true, f_minus));
      ASSERT_TRUE(nlp.eval_g(nn, minus.data(), false, m, g_minus.data()));
      const double fd = (f_plus - f_minus) / (2 * h);
      EXPECT_NEAR(grad[j], fd, 1e-5 * std::max(1.0, std::abs(fd))) << "d f / d u_" << j << " (trial " << trial << ")";
      for (Ipopt::Index i = 0; i < m; ++i)
        jac_fd[static_cast<std::size_t>(i) * n + j] =
            (g_plus[static_cast<std::size_t>(i)] - g_minus[static_cast<std::size_t>(i)]) / (2 * h);
    }
    double largest = 0.0;
    for (Ipopt::Index e = 0; e < nnz; ++e) {
      const std::size_t i = static_cast<std::size_t>(rows[static_cast<std::size_t>(e)]);
      const std::size_t j = static_cast<std::size_t>(cols[static_cast<std::size_t>(e)]);
      const double fd = jac_fd[i * n + j];
      largest = std::max(largest, std::abs(fd));
      EXPECT_NEAR(jac[static_cast<std::size_t>(e)], fd, 1e-6 * std::max(1.0, std::abs(fd)))
          << "d g_" << i << " / d u_" << j << " (trial " << trial << ")";
    }
    EXPECT_GT(largest, 0.1);  // the constraints do depend on the controls
  }
}

}  // namespace
}  // namespace saferpath
