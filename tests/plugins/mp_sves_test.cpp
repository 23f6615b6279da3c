#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "../support/plugin_factory.h"
#include "analytic_fields.h"
#include "scaling_reference.h"
#include "saferpath/config_validation.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/refiner.h"
#include "saferpath/tube.h"
#include "objective_parameters.h"
#include "scaling_objective.h"
#include "sves_optimizer.h"
#include "sves_parameters.h"

namespace saferpath {
namespace {

using refiner::SvesOptimizer;
using refiner::SvesParticle;
using refiner::SvesSettings;

// Guidance curving right: x = 0.3 k, y = -0.08 k^2 (k = 0..5), ending at (1.5, -2.0).
Trajectory curving_right() {
  std::vector<Point2> p;
  for (int k = 0; k < 6; ++k) p.push_back({0.3 * k, -0.08 * k * k});
  return Trajectory::from_points(p, 0.5, Frame::kRobot);
}

class MpSves : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new PluginRegistry(Logger(LogLevel::kOff));
    registry_->load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
  }
  static void TearDownTestSuite() { delete registry_; }

  std::unique_ptr<Refiner> make(const std::string& yaml, std::uint64_t seed = 1) {
    return test::make_plugin<Refiner>(*registry_, robot_, yaml, seed);
  }

  Refinement run(Refiner& r, const Trajectory& t, const ScoreField& f) { return r.refine({t, f, state_}); }

  static PluginRegistry* registry_;
  RobotDescription robot_;  // width 0.3
  RobotState state_;
};
PluginRegistry* MpSves::registry_ = nullptr;

using test::scaling_tracking_cost;

TEST_F(MpSves, HalfPlaneObstacleGivesTheNearestFeasibleScaling) {
  // Obstacle where y < -0.5; the guidance ends at y = -2.0. With the safety reward off
  // (lambda_s = 0) the problem is "the feasible scaling nearest to the guidance". Golden
  // answer: a brute-force grid over W, feasibility by the dense independent tube check.
  const test::HalfPlaneField field(-0.5, 0.5);
  const Trajectory guidance = curving_right();
  EXPECT_FALSE(check_tube(guidance, field, 0.3, -0.08).safe);  // the guidance itself is not safe
  const double best = test::nearest_feasible_scaling(guidance, field);
  ASSERT_LT(best, 1e17);

  auto r = make("{plugin: mp_sves, samples: 64, iterations: 20, safety_weight: 0, search_margin: 0}");
  const Refinement out = run(*r, guidance, field);
  ASSERT_TRUE(out.feasible) << out.brief_report();
  EXPECT_TRUE(check_tube(out.trajectory, field, 0.3, -0.08).safe);
  const double found = scaling_tracking_cost(guidance, out.parameters[0], out.parameters[1]);
  EXPECT_LE(found, best * 1.03) << out.brief_report() << " grid optimum " << best;
  EXPECT_EQ(out.trajectory.frame, Frame::kRobot);
  EXPECT_GT(out.evaluations, 0);
}

TEST_F(MpSves, SafetyRewardTradesClosenessForClearance) {
  // The paper's objective with the official weights (lambda_s = 50) rewards low scores. Against
  // the nearest feasible scaling (the lowest tracking cost that passes the dense check, by brute
  // force over W) the answer gives up closeness for clearance: a higher tracking cost and a
  // lower (safer) worst tube score.
  const test::HalfPlaneField field(-0.5, 0.5);
  const Trajectory guidance = curving_right();
  Trajectory nearest;
  const double nearest_cost = test::nearest_feasible_scaling(guidance, field, &nearest);
  ASSERT_LT(nearest_cost, 1e17);
  auto r = make("{plugin: mp_sves}");
  const Refinement out = run(*r, guidance, field);
  ASSERT_TRUE(out.feasible) << out.brief_report();
  const TubeCheck chosen = check_tube(out.trajectory, field, 0.3, -0.08);
  EXPECT_TRUE(chosen.safe);
  const double chosen_cost = scaling_tracking_cost(guidance, out.parameters[0], out.parameters[1]);
  EXPECT_GT(chosen_cost, 1.05 * nearest_cost) << out.brief_report();  // less close
  const double nearest_worst = check_tube(nearest, field, 0.3, -0.08).max_score;
  EXPECT_LT(chosen.max_score, nearest_worst - 0.05) << "nearest " << nearest_worst;  // more clearance
}

TEST_F(MpSves, CorridorKeepsTheTubeInside) {
  const test::CorridorField field(0.45, 0.3);
  auto r = make("{plugin: mp_sves}");
  const Refinement out = run(*r, curving_right(), field);
  ASSERT_TRUE(out.feasible);
  EXPECT_TRUE(check_tube(out.trajectory, field, 0.3, -0.08).safe);
  EXPECT_LT(std::abs(out.parameters[1]), 0.2);
}

TEST_F(MpSves, AlreadyFeasibleGuidanceKeepsWEqualToIdentity) {
  const UniformScoreField free(-1.0);
  auto r = make("{plugin: mp_sves, warm_start: false}");
  const Trajectory guidance = curving_right();
  const Refinement out = run(*r, guidance, free);
  ASSERT_TRUE(out.feasible);
  EXPECT_NEAR(out.parameters[0], 1.0, 1e-12);
  EXPECT_NEAR(out.parameters[1], 1.0, 1e-12);
  for (std::size_t k = 0; k < guidance.size(); ++k) {
    EXPECT_NEAR(out.trajectory.poses[k].x, guidance.poses[k].x, 1e-12);
    EXPECT_NEAR(out.trajectory.poses[k].y, guidance.poses[k].y, 1e-12);
  }
}

TEST_F(MpSves, AnUnverifiedAnswerCarriesTheClaimASupervisorReChecks) {
  const UniformScoreField free(-1.0);
  const Trajectory guidance = curving_right();
  const Refinement checked = run(*make("{plugin: mp_sves, warm_start: false}"), guidance, free);
  ASSERT_TRUE(checked.feasible);
  EXPECT_FALSE(checked.unchecked_claim.has_value());  // verified on the dense tube: nothing to re-check

  const Refinement unchecked =
      run(*make("{plugin: mp_sves, warm_start: false, verify: false, threshold: -0.1, tube_margin: 0.05}"), guidance, free);
  ASSERT_TRUE(unchecked.feasible);
  ASSERT_TRUE(unchecked.unchecked_claim.has_value());
  EXPECT_DOUBLE_EQ(unchecked.unchecked_claim->threshold, -0.1);
  EXPECT_DOUBLE_EQ(unchecked.unchecked_claim->width, 0.3 + 2 * 0.05);  // robot width + 2 tube_margin
  EXPECT_EQ(unchecked.unchecked_claim->first_pose, 1u);
}

TEST_F(MpSves, BlockedEverywhereIsInfeasibleAndLeavesTheGuidance) {
  const UniformScoreField blocked(1.0);
  auto r = make("{plugin: mp_sves}");
  const Trajectory guidance = curving_right();
  const Refinement out = run(*r, guidance, blocked);
  EXPECT_FALSE(out.feasible);
  EXPECT_EQ(out.status, "infeasible");
  ASSERT_EQ(out.trajectory.size(), guidance.size());
  for (std::size_t k = 0; k < guidance.size(); ++k) EXPECT_DOUBLE_EQ(out.trajectory.poses[k].y, guidance.poses[k].y);
  // The fields agree: the guidance's W = I and the objective's cost of it, the best sample named.
  ASSERT_EQ(out.parameters.size(), 2u);
  EXPECT_EQ(out.parameters[0], 1.0);
  EXPECT_EQ(out.parameters[1], 1.0);
  const Parameters defaults = ParameterValidator(registry_).validate_or_throw(
      ConfigNode::map({}), registry_->get(InterfaceKind::kRefiner, "mp_sves").schema);
  refiner::ScalingObjective objective(guidance, blocked, refiner::scaling_objective_settings(defaults, robot_));
  EXPECT_DOUBLE_EQ(out.cost, objective.evaluate(1.0, 1.0).cost);
  EXPECT_NE(out.message.find("best sample w = ("), std::string::npos) << out.message;
}

TEST_F(MpSves, SameSeedSameResultDifferentSeedDifferentSamples) {
  const test::HalfPlaneField field(-0.5, 0.5);
  auto a = make("{plugin: mp_sves}", 7), b = make("{plugin: mp_sves}", 7), c = make("{plugin: mp_sves}", 8);
  const Refinement ra = run(*a, curving_right(), field), rb = run(*b, curving_right(), field),
                   rc = run(*c, curving_right(), field);
  EXPECT_EQ(ra.parameters, rb.parameters);
  EXPECT_EQ(ra.cost, rb.cost);
  EXPECT_NE(ra.parameters, rc.parameters);
  // reset() restores the initial state: the same answer again.
  a->reset();
  EXPECT_EQ(run(*a, curving_right(), field).parameters, ra.parameters);
}

TEST_F(MpSves, WarmStartBeginsAtThePreviousSolution) {
  // A search too small to find the half plane's feasible scalings reliably (one particle, two
  // samples, one iteration; wide samples so that it does now and then). Once the warm refiner
  // has found one, every later frame on the same field starts from it: its mean is evaluated
  // first, so every frame is feasible and the cost never rises. The cold refiner, always
  // starting from the infeasible W = I, fails on most frames.
  const test::HalfPlaneField field(-0.5, 0.5);
  const char* settings = "particles: 1, samples: 2, iterations: 1, initial_std: 0.6";
  auto cold = make(std::string("{plugin: mp_sves, warm_start: false, ") + settings + "}");
  auto warm = make(std::string("{plugin: mp_sves, warm_start: true, ") + settings + "}");
  ASSERT_FALSE(check_tube(curving_right(), field, 0.3, -0.08).safe);  // W = I is not feasible
  Refinement w = run(*warm, curving_right(), field);
  int frames = 1;
  for (; frames < 200 && !w.feasible; ++frames) w = run(*warm, curving_right(), field);
  ASSERT_TRUE(w.feasible) << "the small search found nothing in 200 frames";
  int cold_feasible = 0;
  for (int i = 0; i < 20; ++i) {
    const Refinement next = run(*warm, curving_right(), field);
    ASSERT_TRUE(next.feasible) << "frame " << i << " after the first feasible one";
    EXPECT_LE(next.cost, w.cost + 1e-12);
    w = next;
    cold_feasible += run(*cold, curving_right(), field).feasible ? 1 : 0;
  }
  EXPECT_LT(cold_feasible, 10);
}

TEST_F(MpSves, RejectsBoundsWithoutIdentity) {
  EXPECT_THROW(make("{plugin: mp_sves, scale_bounds: [1.5, 3, -1, 1]}"), ConfigError);
}

TEST(ScalingObjective, TubePointsEqualTheCoreTubeOfTheScaledTrajectory) {
  // The objective builds its tube without trigonometry; it must be exactly the core's tube.
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> w(-2.0, 2.0);
  std::vector<Point2> p{{0, 0}, {0, 0}, {0.3, 0.1}, {0.6, 0.1}, {0.6, 0.1}, {0.9, -0.4}, {1.2, -0.5}};
  const Trajectory guidance = Trajectory::from_points(p, 0.5, Frame::kRobot);
  const UniformScoreField field(-1.0);
  refiner::ScalingObjectiveSettings settings = refiner::scaling_objective_defaults();
  settings.tube.width = 0.4;
  settings.tube.lateral_points = 4;
  settings.tube.interpolation = 2;
  settings.tube.first_pose = 1;
  refiner::ScalingObjective objective(guidance, field, settings);
  for (int i = 0; i < 100; ++i) {
    const double wx = i == 0 ? 0.0 : w(rng), wy = i == 0 ? 0.0 : w(rng);  // W = 0: nothing moves
    objective.evaluate(wx, wy);
    std::vector<Point2> expected;
    append_tube_points(objective.trajectory(wx, wy).poses, settings.tube, expected);
    const std::vector<Point2> got = objective.last_tube_points();
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      EXPECT_NEAR(got[k].x, expected[k].x, 1e-12) << i << " " << k;
      EXPECT_NEAR(got[k].y, expected[k].y, 1e-12) << i << " " << k;
    }
  }
  // Tracking cost of W = I is zero, and the uniform field adds lambda_s * (-1) per point.
  settings.penalty_weight = 0;
  refiner::ScalingObjective identity(guidance, field, settings);
  const auto e = identity.evaluate(1.0, 1.0);
  EXPECT_NEAR(e.cost, -50.0 * static_cast<double>(tube_point_count(guidance.size(), settings.tube)), 1e-9);
  EXPECT_TRUE(e.feasible);
}

TEST(ScalingObjective, SearchMarginTightensFeasibilityAndPenaltyButNotTheThreshold) {
  // A uniform field at -0.09: feasible for delta = -0.08, not for delta - margin = -0.10.
  const Trajectory guidance = curving_right();
  const UniformScoreField field(-0.09);
  refiner::ScalingObjectiveSettings settings = refiner::scaling_objective_defaults();
  settings.tube.width = 0.3;
  settings.safety_weight = 0;
  settings.penalty_weight = 1;
  settings.search_margin = 0.0;
  refiner::ScalingObjective plain(guidance, field, settings);
  const auto a = plain.evaluate(1.0, 1.0);
  EXPECT_TRUE(a.feasible);
  EXPECT_NEAR(a.cost, 0.0, 1e-12);  // tracking of W = I is zero up to rounding
  settings.search_margin = 0.02;
  refiner::ScalingObjective margin(guidance, field, settings);
  const auto b = margin.evaluate(1.0, 1.0);
  EXPECT_FALSE(b.feasible);
  // The penalty is the violation of the tightened limit: 0.01 per tube point.
  EXPECT_NEAR(b.cost, 0.01 * static_cast<double>(tube_point_count(guidance.size(), settings.tube)), 1e-9);
}

// ---- The update rules of the optimiser itself ----

TEST(SvesOptimizer, OfficialSingleGaussianStepByHand) {
  // P = 1, gamma = 0: the official rule. mu = (1, 1), C = 0.04 I, eta = 0.7, three samples with
  // costs 3, 1, 2; adaptive temperature lambda = max(0.02, (3 - 1) / 10) = 0.2.
  SvesSettings s = refiner::sves_defaults();
  s.particles = 1;
  s.kernel_weight = 0.0;
  s.step = 0.7;
  s.max_variance = 10.0;
  SvesOptimizer opt(s, 1);
  const std::vector<double> costs{3.0, 1.0, 2.0};
  EXPECT_DOUBLE_EQ(opt.temperature_for(costs), 0.2);
  const std::vector<double> w = SvesOptimizer::softmax_weights(costs, 0.2);
  const double z = std::exp(-10.0) + 1.0 + std::exp(-5.0);
  EXPECT_NEAR(w[0], std::exp(-10.0) / z, 1e-15);
  EXPECT_NEAR(w[1], 1.0 / z, 1e-15);
  EXPECT_NEAR(w[2], std::exp(-5.0) / z, 1e-15);

  SvesParticle particle{{1.0, 1.0}, 0.04 * Eigen::Matrix2d::Identity()};
  const std::vector<Eigen::Vector2d> samples{{1.1, 0.9}, {0.8, 1.2}, {1.0, 1.0}};
  opt.update(particle, samples.data(), w, Eigen::Vector2d::Zero());
  // mu' = mu + eta * sum w_i d_i, with d = (0.1, -0.1), (-0.2, 0.2), (0, 0).
  const double mx = 1.0 + 0.7 * (w[0] * 0.1 + w[1] * -0.2);
  const double my = 1.0 + 0.7 * (w[0] * -0.1 + w[1] * 0.2);
  EXPECT_NEAR(particle.mean.x(), mx, 1e-14);
  EXPECT_NEAR(particle.mean.y(), my, 1e-14);
  // C' = C + eta * sum (w_i - 1/3) d_i d_i^T: d_0 d_0^T = 0.01 [1 -1; -1 1], d_1 d_1^T = 0.04 [1 -1; -1 1].
  const double a = 0.7 * ((w[0] - 1.0 / 3) * 0.01 + (w[1] - 1.0 / 3) * 0.04);
  EXPECT_NEAR(particle.covariance(0, 0), 0.04 + a, 1e-14);
  EXPECT_NEAR(particle.covariance(1, 1), 0.04 + a, 1e-14);
  EXPECT_NEAR(particle.covariance(0, 1), -a, 1e-14);
}

TEST(SvesOptimizer, SoftmaxNeverNaN) {
  const std::vector<double> huge{1e6, 1e6 + 1.0, 1e6 + 50.0};
  std::vector<double> w = SvesOptimizer::softmax_weights(huge, 0.02);
  double sum = 0;
  for (double x : w) {
    EXPECT_TRUE(std::isfinite(x));
    sum += x;
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_NEAR(w[0], 1.0, 1e-12);
  w = SvesOptimizer::softmax_weights({-1850.0, -1850.0, -1850.0}, 0.02);  // official overflow case
  for (double x : w) EXPECT_NEAR(x, 1.0 / 3, 1e-15);
  w = SvesOptimizer::softmax_weights({std::nan(""), 2.0, HUGE_VAL}, 1.0);
  EXPECT_EQ(w[0], 0.0);
  EXPECT_EQ(w[1], 1.0);
  EXPECT_EQ(w[2], 0.0);
}

TEST(SvesOptimizer, HugeAndEqualCostsStayFinite) {
  SvesSettings s = refiner::sves_defaults();
  SvesOptimizer opt(s, 3);
  const auto equal = opt.minimize([](const Eigen::Vector2d&) { return refiner::SvesEvaluation{1e6, false}; }, {1, 1});
  EXPECT_TRUE(equal.best.allFinite());
  for (const SvesParticle& p : equal.particles) {
    EXPECT_TRUE(p.mean.allFinite());
    EXPECT_TRUE(p.covariance.allFinite());
  }
  EXPECT_FALSE(equal.feasible);
}

TEST(SvesOptimizer, CovarianceRepairKeepsItPositiveDefiniteAndBounded) {
  SvesSettings s = refiner::sves_defaults();
  s.min_variance = 1e-4;
  s.max_variance = 0.5;
  SvesOptimizer opt(s, 1);
  Eigen::Matrix2d bad;
  bad << 0.1, 0.3, 0.3, 0.1;  // eigenvalues 0.4 and -0.2
  const Eigen::Matrix2d fixed = opt.repair_covariance(bad);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(fixed);
  EXPECT_NEAR(eig.eigenvalues()[0], 1e-4, 1e-12);
  EXPECT_NEAR(eig.eigenvalues()[1], 0.4, 1e-12);
  EXPECT_EQ(Eigen::LLT<Eigen::Matrix2d>(fixed).info(), Eigen::Success);
}

TEST(SvesOptimizer, RepulsionPushesMeansApart) {
  // A flat objective: the cost-driven steps are the samples' noise only. The same random stream
  // (same seed) with and without repulsion: with it the means end farther apart.
  const auto flat = [](const Eigen::Vector2d&) { return refiner::SvesEvaluation{1.0, true}; };
  const auto mean_distance = [&](double gamma) {
    SvesSettings s = refiner::sves_defaults();
    s.particles = 4;
    s.kernel_weight = gamma;
    s.bandwidth = 0.2;
    s.iterations = 30;
    SvesOptimizer opt(s, 11);
    const auto r = opt.minimize(flat, {1, 1});
    double sum = 0.0;
    for (std::size_t p = 0; p < r.particles.size(); ++p)
      for (std::size_t q = p + 1; q < r.particles.size(); ++q) sum += (r.particles[p].mean - r.particles[q].mean).norm();
    return sum / 6.0;
  };
  EXPECT_GT(mean_distance(1.0), mean_distance(0.0) + 0.1);
  // The repulsion direction: away from the other particle.
  std::vector<SvesParticle> two{{{0, 0}, Eigen::Matrix2d::Identity()}, {{1, 0}, Eigen::Matrix2d::Identity()}};
  EXPECT_LT(SvesOptimizer::repulsion(two, 0, 1.0).x(), 0.0);
  EXPECT_GT(SvesOptimizer::repulsion(two, 1, 1.0).x(), 0.0);
}

TEST(SvesOptimizer, RepulsionIsSvgdsAverageOverTheParticles) {
  // g_p = (1/P) sum_q (mu_p - mu_q) / sigma^2 exp(-|mu_p - mu_q|^2 / (2 sigma^2)), by hand:
  // two particles 1 apart, sigma = 1: g_0 = -(1/2) e^{-1/2}.
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  std::vector<SvesParticle> two{{{0, 0}, I}, {{1, 0}, I}};
  EXPECT_NEAR(SvesOptimizer::repulsion(two, 0, 1.0).x(), -0.5 * std::exp(-0.5), 1e-15);
  EXPECT_NEAR(SvesOptimizer::repulsion(two, 0, 1.0).y(), 0.0, 1e-15);
  // Four particles on a unit square, sigma = 0.5: from the corner (0, 0), the neighbours at
  // (1, 0) and (0, 1) (distance 1) and the far corner (1, 1) (distance sqrt 2).
  std::vector<SvesParticle> square{{{0, 0}, I}, {{1, 0}, I}, {{0, 1}, I}, {{1, 1}, I}};
  const double near = 1.0 / 0.25 * std::exp(-1.0 / 0.5), far = 1.0 / 0.25 * std::exp(-2.0 / 0.5);
  const Eigen::Vector2d g = SvesOptimizer::repulsion(square, 0, 0.5);
  EXPECT_NEAR(g.x(), -(near + far) / 4.0, 1e-15);
  EXPECT_NEAR(g.y(), -(near + far) / 4.0, 1e-15);
  // The median bandwidth: sigma^2 = median d^2 / (2 ln(P + 1)); the square's six d^2 are
  // 1, 1, 1, 1, 2, 2 (the upper median of an even count is 1).
  EXPECT_NEAR(SvesOptimizer::median_bandwidth(square), std::sqrt(1.0 / (2.0 * std::log(5.0))), 1e-15);
}

// Pairwise distances of the final means, and their distance to the box bounds.
struct Spread {
  double closest_pair = 1e9, closest_to_bound = 1e9;
};
Spread spread_of(const refiner::SvesResult& r, const SvesSettings& s) {
  Spread out;
  for (std::size_t p = 0; p < r.particles.size(); ++p) {
    const Eigen::Vector2d& m = r.particles[p].mean;
    out.closest_to_bound = std::min({out.closest_to_bound, (m - s.lower).minCoeff(), (s.upper - m).minCoeff()});
    for (std::size_t q = p + 1; q < r.particles.size(); ++q)
      out.closest_pair = std::min(out.closest_pair, (m - r.particles[q].mean).norm());
  }
  return out;
}

TEST(SvesOptimizer, DefaultRepulsionKeepsParticlesSpreadInsideTheBoundsOnAFlatObjective) {
  // The defaults (gamma = 0.2, eta = 0.7, the median bandwidth) and the refiner's scaling bounds.
  // A flat objective gives the cost-driven step nothing, so only the repulsion moves the
  // means: they must stay apart, and the push must fade with distance instead of driving them
  // to the bounds.
  SvesSettings s = refiner::sves_defaults();
  s.lower = {0.2, -3.0};  // the refiner's default scale_bounds
  s.upper = {3.0, 3.0};
  const auto flat = [](const Eigen::Vector2d&) { return refiner::SvesEvaluation{1.0, true}; };
  for (int iterations : {10, 30}) {
    s.iterations = iterations;
    SvesOptimizer opt(s, 3);
    const Spread spread = spread_of(opt.minimize(flat, {1, 1}), s);
    EXPECT_GT(spread.closest_pair, 0.2) << iterations << " iterations";
    EXPECT_GT(spread.closest_to_bound, 0.05) << iterations << " iterations";
  }
}

TEST(SvesOptimizer, DefaultRepulsionStillConvergesOnAQuadraticBowl) {
  // A bowl with its minimum at (0.8, 0.4) inside the bounds, started at W = I: with the default
  // repulsion every particle's mean ends near the minimum, and the best sample nearer still.
  SvesSettings s = refiner::sves_defaults();
  s.lower = {0.2, -3.0};  // the refiner's default scale_bounds
  s.upper = {3.0, 3.0};
  s.iterations = 20;
  const Eigen::Vector2d minimum(0.8, 0.4);
  const auto bowl = [&](const Eigen::Vector2d& w) {
    return refiner::SvesEvaluation{100.0 * (w - minimum).squaredNorm(), true};
  };
  SvesOptimizer opt(s, 5);
  const refiner::SvesResult r = opt.minimize(bowl, {1, 1});
  EXPECT_LT((r.best - minimum).norm(), 0.03);
  for (const SvesParticle& p : r.particles) EXPECT_LT((p.mean - minimum).norm(), 0.15) << p.mean.transpose();
  EXPECT_GT(spread_of(r, s).closest_to_bound, 0.1);
}

}  // namespace
}  // namespace saferpath
