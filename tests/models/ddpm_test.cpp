// NoMaD's DDPM sampler: the schedule against docs/official-code.md §G.5's table, single steps and a whole
// run against hand computations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ddpm.h"

namespace saferpath::nomad {
namespace {

// docs/official-code.md §G.5: t, beta_t, alpha-bar_t, coef x0, coef x_t, sigma_t (6 decimals).
constexpr double kTable[10][6] = {
    {9, 0.999000, 0.000024, 0.155064, 0.030862, 0.987399}, {8, 0.743829, 0.024092, 0.233740, 0.469853, 0.830970},
    {7, 0.536998, 0.094046, 0.267143, 0.598518, 0.687273}, {6, 0.404003, 0.203121, 0.295971, 0.638617, 0.578098},
    {5, 0.309883, 0.340810, 0.330356, 0.637874, 0.487794}, {4, 0.237282, 0.493844, 0.377217, 0.608252, 0.406521},
    {3, 0.177190, 0.647478, 0.445877, 0.548310, 0.327271}, {2, 0.124396, 0.786911, 0.553418, 0.444811, 0.243172},
    {1, 0.075494, 0.898706, 0.734819, 0.264904, 0.144219}, {0, 0.027907, 0.972093, 1.000000, 0.000000, 0.0}};

TEST(Ddpm, ScheduleMatchesTheReferenceTable) {
  const DdpmSchedule schedule(10);
  ASSERT_EQ(schedule.steps(), 10);
  for (const auto& row : kTable) {
    const StepCoefficients& c = schedule.at(static_cast<int>(row[0]));
    SCOPED_TRACE("t = " + std::to_string(static_cast<int>(row[0])));
    EXPECT_NEAR(c.beta, row[1], 5e-7);
    EXPECT_NEAR(c.alpha_bar, row[2], 5e-7);
    EXPECT_NEAR(c.x0_coef, row[3], 5e-7);
    EXPECT_NEAR(c.xt_coef, row[4], 5e-7);
    EXPECT_NEAR(c.sigma, row[5], 5e-7);
  }
  EXPECT_EQ(schedule.at(0).sigma, 0.0);
  EXPECT_EQ(schedule.at(9).beta, 0.999);  // the cap
  EXPECT_THROW(schedule.at(10), std::out_of_range);
}

TEST(Ddpm, LastStepWithoutNoiseReturnsTheClippedEstimate) {
  // t = 0: coef x0 = 1, coef x_t = 0, no noise: x_{-1} = clip((x - sqrt(1 - abar_0) eps) / sqrt(abar_0)).
  const DdpmSchedule schedule(10);
  const double abar0 = schedule.at(0).alpha_bar;
  std::vector<float> x{0.5f, -0.2f, 3.0f, 0.0f};
  const std::vector<float> eps{0.0f, 0.1f, 0.0f, -10.0f};
  ddpm_step(schedule.at(0), eps, {}, x);
  EXPECT_NEAR(x[0], 0.5 / std::sqrt(abar0), 1e-6);
  EXPECT_NEAR(x[0], 0.507126, 1e-6);  // 0.5 / sqrt(0.972093), by hand
  EXPECT_NEAR(x[1], (-0.2 - std::sqrt(1 - abar0) * 0.1) / std::sqrt(abar0), 1e-6);  // -0.219815
  EXPECT_EQ(x[2], 1.0f);   // clipped
  EXPECT_EQ(x[3], 1.0f);   // (0 + 10 sqrt(1 - abar0)) / sqrt(abar0) = 1.69 -> clipped
}

TEST(Ddpm, OneStepIsTheWeightedSumPlusScaledNoise) {
  const DdpmSchedule schedule(10);
  const StepCoefficients& c = schedule.at(5);
  std::vector<float> x{0.3f};
  ddpm_step(c, {0.2f}, {-1.5f}, x);
  const double x0 = (0.3 - std::sqrt(1 - c.alpha_bar) * 0.2) / std::sqrt(c.alpha_bar);  // within [-1, 1]
  EXPECT_NEAR(x[0], c.x0_coef * x0 + c.xt_coef * 0.3 + c.sigma * -1.5, 1e-6);
}

// eps(x, t) = 0.1 t x - 0.05, a known function of the sample and the timestep.
class LinearNoise final : public NoisePredictor {
 public:
  void predict(const std::vector<float>& sample, int t, std::vector<float>& noise) override {
    noise.resize(sample.size());
    for (std::size_t i = 0; i < sample.size(); ++i) noise[i] = static_cast<float>(0.1 * t * sample[i] - 0.05);
    timesteps.push_back(t);
  }
  std::vector<int> timesteps;
};

// z = the same scripted value for every element of a step: 0.5, -0.25, 0.5, -0.25, ...
class ScriptedNoise final : public GaussianSource {
 public:
  void fill(std::vector<float>& out) override {
    std::fill(out.begin(), out.end(), calls++ % 2 == 0 ? 0.5f : -0.25f);
  }
  int calls = 0;
};

TEST(Ddpm, FullRunMatchesAHandComputationWithTheTableCoefficients) {
  // The same recursion written out with docs/official-code.md §G.5's 6-decimal table (not the schedule code).
  const std::vector<float> x_init{0.8f, -1.3f, 0.05f};
  std::vector<double> expected(x_init.begin(), x_init.end());
  int call = 0;
  for (const auto& row : kTable) {
    const double t = row[0], abar = row[2], c0 = row[3], c1 = row[4], sigma = row[5];
    const double z = t > 0 ? (call++ % 2 == 0 ? 0.5 : -0.25) : 0.0;
    for (double& x : expected) {
      const double eps = 0.1 * t * x - 0.05;
      const double x0 = std::clamp((x - std::sqrt(1 - abar) * eps) / std::sqrt(abar), -1.0, 1.0);
      x = c0 * x0 + c1 * x + sigma * z;
    }
  }
  LinearNoise net;
  ScriptedNoise noise;
  const DdpmSchedule schedule(10);
  const std::vector<float> x = ddpm_sample(schedule, net, x_init, noise);
  ASSERT_EQ(x.size(), 3u);
  // The table's rounding (and alpha-bar_9 = 2.4e-5 given to 6 decimals) bounds the agreement.
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], expected[i], 2e-4) << i;
  EXPECT_EQ(net.timesteps, (std::vector<int>{9, 8, 7, 6, 5, 4, 3, 2, 1, 0}));
  EXPECT_EQ(noise.calls, 9);  // noise at t = 9 ... 1 only
}

TEST(Ddpm, SeededNoiseIsReproducibleAndStandardNormal) {
  SeededGaussian a(42), b(42), c(43);
  std::vector<float> va(20000), vb(20000), vc(20000);
  a.fill(va);
  b.fill(vb);
  c.fill(vc);
  EXPECT_EQ(va, vb);
  EXPECT_NE(va, vc);
  double mean = 0, var = 0;
  for (float v : va) mean += v;
  mean /= va.size();
  for (float v : va) var += (v - mean) * (v - mean);
  var /= va.size();
  EXPECT_NEAR(mean, 0.0, 0.03);
  EXPECT_NEAR(var, 1.0, 0.04);
}

TEST(Ddpm, NetworkErrorsSurface) {
  class Broken final : public NoisePredictor {
   public:
    void predict(const std::vector<float>&, int, std::vector<float>& noise) override { noise.assign(1, NAN); }
  } broken;
  ScriptedNoise noise;
  EXPECT_THROW(ddpm_sample(DdpmSchedule(10), broken, {0.0f, 0.0f}, noise), std::runtime_error);
}

}  // namespace
}  // namespace saferpath::nomad
