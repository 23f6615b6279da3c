// The lane-written arithmetic of the scaling objective (plugins/refiner/common/scaling_kernels.h)
// and its atan2 (plugins/simd/lanes_math.h): accuracy against libm, and every instruction set
// giving the portable version's bits.
#include <algorithm>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "analytic_fields.h"
#include "cpu_features.h"
#include "lanes_math.h"
#include "lanes_one.h"
#include "objective_parameters.h"
#include "saferpath/tube.h"
#include "scaling_kernels.h"
#include "scaling_objective.h"

namespace saferpath {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

double lane_atan2(double y, double x) { return simd::lane_atan2<simd::OneLane>(y, x); }

TEST(LaneAtan2, AgreesWithLibmToOneEMinus15) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), exponent(-30.0, 30.0);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double y = unit(rng) * std::exp2(exponent(rng) * (i % 4 == 0)), x = unit(rng) * std::exp2(exponent(rng) * (i % 8 == 0));
    worst = std::max(worst, std::abs(lane_atan2(y, x) - std::atan2(y, x)));
  }
  EXPECT_LT(worst, 1e-15);
  // Octant edges and the reduction's switch at tan(pi/8).
  const double t = std::tan(M_PI / 8);
  for (const double y : {t, std::nextafter(t, 0.0), std::nextafter(t, 1.0), 1.0, 1e-300, 0.5})
    for (const double x : {1.0, -1.0, 1.0 + 1e-16, -0.999999})
      for (const double sy : {1.0, -1.0}) {
        EXPECT_NEAR(lane_atan2(sy * y, x), std::atan2(sy * y, x), 1e-15) << y << " " << x;
        EXPECT_NEAR(lane_atan2(x, sy * y), std::atan2(x, sy * y), 1e-15) << x << " " << y;
      }
}

TEST(LaneAtan2, SignedZerosAxesAndNaN) {
  EXPECT_TRUE(same_bits(lane_atan2(0.0, 1.0), 0.0));
  EXPECT_TRUE(same_bits(lane_atan2(-0.0, 1.0), -0.0));
  EXPECT_TRUE(same_bits(lane_atan2(0.0, 0.0), 0.0));
  EXPECT_TRUE(same_bits(lane_atan2(-0.0, 0.0), -0.0));
  EXPECT_DOUBLE_EQ(lane_atan2(0.0, -0.0), M_PI);
  EXPECT_DOUBLE_EQ(lane_atan2(-0.0, -0.0), -M_PI);
  EXPECT_DOUBLE_EQ(lane_atan2(0.0, -2.0), M_PI);
  EXPECT_DOUBLE_EQ(lane_atan2(-0.0, -2.0), -M_PI);
  EXPECT_DOUBLE_EQ(lane_atan2(3.0, 0.0), M_PI / 2);
  EXPECT_DOUBLE_EQ(lane_atan2(-3.0, -0.0), -M_PI / 2);
  EXPECT_DOUBLE_EQ(lane_atan2(1.0, 1.0), M_PI / 4);
  EXPECT_DOUBLE_EQ(lane_atan2(-1.0, -1.0), -3 * M_PI / 4);
  EXPECT_TRUE(std::isnan(lane_atan2(std::nan(""), 1.0)));
  EXPECT_TRUE(std::isnan(lane_atan2(1.0, std::nan(""))));
}

// A guidance with degenerate segments (a repeated first pose and a repeated middle pose), and
// scalings that also make every segment degenerate (W = 0) or only one axis vanish.
struct Case {
  Trajectory guidance;
  refiner::ScalingObjectiveSettings settings;
  std::vector<double> w;  // interleaved (w_x, w_y)
};

Case make_case(std::size_t samples) {
  Case c;
  c.settings = refiner::scaling_objective_defaults();
  const std::vector<Point2> p{{0, 0}, {0, 0}, {0.3, 0.1}, {0.6, 0.1}, {0.6, 0.1}, {0.9, -0.4}, {1.2, -0.5}};
  c.guidance = Trajectory::from_points(p, 0.5, Frame::kRobot);
  c.settings.tube.width = 0.4;
  c.settings.tube.lateral_points = 3;
  c.settings.tube.interpolation = 2;
  c.settings.tube.first_pose = 1;
  c.settings.regularization_weight = 0.7;
  c.settings.smoothness_weight = 5.0;
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> scale(-2.5, 2.5);
  for (std::size_t i = 0; i < samples; ++i) {
    double wx = scale(rng), wy = scale(rng);
    if (i % 7 == 0) wx = 0.0;
    if (i % 11 == 0) wy = 0.0;
    if (i == 5) wx = wy = 0.0;
    c.w.push_back(wx);
    c.w.push_back(wy);
  }
  return c;
}

// Through the objective: one batch call gives, sample by sample, the one-sample results.
TEST(ScalingObjective, BatchEvaluationEqualsOneSampleEvaluations) {
  const Case c = make_case(43);
  const test::DiscField field({0.6, 0.1}, 0.25, 0.2);  // on the guidance: some samples feasible, some not
  refiner::ScalingObjective batch(c.guidance, field, c.settings), single(c.guidance, field, c.settings);
  std::vector<refiner::ScalingEvaluation> out(43);
  batch.evaluate(c.w.data(), 43, out.data());
  int feasible = 0;
  for (std::size_t i = 0; i < 43; ++i) {
    const refiner::ScalingEvaluation one = single.evaluate(c.w[2 * i], c.w[2 * i + 1]);
    EXPECT_TRUE(same_bits(out[i].cost, one.cost)) << i << ": " << out[i].cost << " vs " << one.cost;
    EXPECT_TRUE(same_bits(out[i].max_score, one.max_score)) << i;
    EXPECT_EQ(out[i].feasible, one.feasible) << i;
    feasible += one.feasible ? 1 : 0;
  }
  EXPECT_GT(feasible, 0);
  EXPECT_LT(feasible, 43);
}

TEST(ScalingObjective, LastSampleScoresReadEachSampleOfABatchInOrder) {
  // 43 samples: groups of 8 (AVX-512), 4 (AVX2) and single ones, whatever the CPU has. Each
  // sample's scores read back from the batch equal the field's scores of its own tube points.
  const Case c = make_case(43);
  const test::DiscField field({0.6, 0.1}, 0.25, 0.2);
  refiner::ScalingObjective batch(c.guidance, field, c.settings), single(c.guidance, field, c.settings);
  std::vector<refiner::ScalingEvaluation> out(43);
  batch.evaluate(c.w.data(), 43, out.data());
  const std::size_t P = batch.points_per_sample();
  ASSERT_GT(P, 0u);
  std::vector<std::vector<double>> read(43, std::vector<double>(P));
  for (std::size_t i = 0; i < 43; ++i) batch.last_sample_scores(i, read[i].data());
  for (std::size_t i = 0; i < 43; ++i) {
    single.evaluate(c.w[2 * i], c.w[2 * i + 1]);
    const std::vector<Point2> points = single.last_tube_points();
    ASSERT_EQ(points.size(), P);
    std::vector<double> expected(P);
    field.score(points.data(), P, expected.data());
    for (std::size_t j = 0; j < P; ++j) EXPECT_TRUE(same_bits(read[i][j], expected[j])) << i << ", point " << j;
    EXPECT_EQ(*std::max_element(read[i].begin(), read[i].end()), out[i].max_score) << i;
  }
}

#if defined(__x86_64__) || defined(__i386__)
using Geometry = std::size_t (*)(const refiner::ScalingShape&, const double*, std::size_t, double*, double*, double*,
                                 double*);
using Finish = std::size_t (*)(const refiner::ScalingShape&, const double*, std::size_t, const double*,
                               const double*, const double*, double*, double*, unsigned char*);
struct Version {
  const char* name;
  std::size_t lanes;
  Geometry geometry;
  Finish finish;
};

// Element of sample `sample`, point `i` in a version's layout (scaling_kernels.h).
std::size_t at(std::size_t sample, std::size_t i, std::size_t lanes, std::size_t points) {
  return (sample - sample % lanes) * points + i * lanes + sample % lanes;
}

TEST(ScalingKernels, EveryInstructionSetGivesThePortableResultsBitForBit) {
  std::vector<Version> versions;
  if (simd::cpu_has_avx2()) versions.push_back({"avx2", 4, &refiner::scaling_geometry_avx2, &refiner::scaling_finish_avx2});
  if (simd::cpu_has_avx512f())
    versions.push_back({"avx512", 8, &refiner::scaling_geometry_avx512, &refiner::scaling_finish_avx512});
  if (versions.empty()) GTEST_SKIP() << "no vector instruction set on this CPU";
  constexpr std::size_t kSamples = 40;  // a multiple of 4 and 8
  const Case c = make_case(kSamples);
  const UniformScoreField unused(0.0);
  const refiner::ScalingObjective objective(c.guidance, unused, c.settings);
  const refiner::ScalingShape& shape = objective.shape();  // the kernels are called directly
  const std::size_t P = shape.point_count;
  std::vector<double> scratch(refiner::scaling_scratch_size(shape.poses));

  std::vector<double> points(2 * P * kSamples), tracking(kSamples), smooth(kSamples);
  ASSERT_EQ(refiner::scaling_geometry_portable(shape, c.w.data(), kSamples, scratch.data(), points.data(),
                                               tracking.data(), smooth.data()),
            kSamples);
  // Scores per sample and point: some NaN, some over the limit, some at it.
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> score(-1.0, 0.2);
  std::vector<double> scores(P * kSamples);
  for (std::size_t k = 0; k < scores.size(); ++k) scores[k] = k % 17 == 0 ? std::nan("") : k % 13 == 0 ? -0.08 : score(rng);
  std::vector<double> cost(kSamples), highest(kSamples);
  std::vector<unsigned char> feasible(kSamples);
  refiner::scaling_finish_portable(shape, c.w.data(), kSamples, scores.data(), tracking.data(), smooth.data(),
                                   cost.data(), highest.data(), feasible.data());

  for (const Version& v : versions) {
    std::vector<double> vp(points.size()), vt(kSamples), vs(kSamples);
    ASSERT_EQ(v.geometry(shape, c.w.data(), kSamples, scratch.data(), vp.data(), vt.data(), vs.data()), kSamples);
    for (std::size_t sample = 0; sample < kSamples; ++sample) {
      ASSERT_TRUE(same_bits(vt[sample], tracking[sample])) << v.name << " tracking " << sample;
      ASSERT_TRUE(same_bits(vs[sample], smooth[sample])) << v.name << " smoothness " << sample;
      for (std::size_t i = 0; i < P; ++i)
        for (int axis = 0; axis < 2; ++axis)
          ASSERT_TRUE(same_bits(vp[2 * at(sample, i, v.lanes, P) + axis], points[2 * (sample * P + i) + axis]))
              << v.name << " sample " << sample << " point " << i;
    }
    std::vector<double> laid_out(scores.size());
    for (std::size_t sample = 0; sample < kSamples; ++sample)
      for (std::size_t i = 0; i < P; ++i) laid_out[at(sample, i, v.lanes, P)] = scores[sample * P + i];
    std::vector<double> vc(kSamples), vh(kSamples);
    std::vector<unsigned char> vf(kSamples);
    ASSERT_EQ(v.finish(shape, c.w.data(), kSamples, laid_out.data(), tracking.data(), smooth.data(), vc.data(),
                       vh.data(), vf.data()),
              kSamples);
    for (std::size_t sample = 0; sample < kSamples; ++sample) {
      EXPECT_TRUE(same_bits(vc[sample], cost[sample])) << v.name << " cost " << sample;
      EXPECT_TRUE(same_bits(vh[sample], highest[sample])) << v.name << " max score " << sample;
      EXPECT_EQ(vf[sample], feasible[sample]) << v.name << " feasible " << sample;
    }
  }
}
#endif

}  // namespace
}  // namespace saferpath
