// The `nlopt`, `ipopt` and `scaling_nlp` refiners on analytic fields.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "../support/plugin_factory.h"
#include "analytic_fields.h"
#include "scaling_reference.h"
#include "saferpath/config_validation.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/refiner.h"
#include "saferpath/tube.h"

namespace saferpath {
namespace {

Trajectory curving_right(int poses = 6) {
  std::vector<Point2> p;
  for (int k = 0; k < poses; ++k) p.push_back({0.3 * k, -0.08 * k * k});
  // dt 1 s: the segments (up to 0.78 m) need at most 0.78 m/s, within the robot's 1 m/s.
  return Trajectory::from_points(p, 1.0, Frame::kRobot);
}

class SolverRefiners : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    registry_ = new PluginRegistry(Logger(LogLevel::kOff));
    registry_->load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
  }
  static void TearDownTestSuite() { delete registry_; }

  std::unique_ptr<Refiner> make(const std::string& yaml, TimeLimits time_limits = TimeLimits::kEnforced) {
    robot_.max_linear_velocity = 1.0;
    robot_.max_angular_velocity = 2.0;
    return test::make_plugin<Refiner>(*registry_, robot_, yaml, 3, nullptr, time_limits);
  }
  // GetParam() with its wall-clock limit per solve (max_solve_time, one name for every solver) set to `seconds`.
  static std::string with_time_limit(const std::string& yaml, const char* seconds) {
    std::string out = yaml;
    out.insert(out.size() - 1, std::string(", max_solve_time: ") + seconds);
    return out;
  }

  static PluginRegistry* registry_;
  RobotDescription robot_;
  RobotState state_;
};
PluginRegistry* SolverRefiners::registry_ = nullptr;

TEST_P(SolverRefiners, FeasibleOnTheHalfPlaneCase) {
  // A clipped field: beyond 0.5 m from the edge the score is flat (+1 or -1), its gradient zero.
  // The gradient solvers of J(W) stall there (docs/algorithms.md, scaling_nlp); they are tested
  // on an unclipped field below.
  if (GetParam().find("scaling_nlp") != std::string::npos) GTEST_SKIP() << "clipped field";
  const test::HalfPlaneField field(-0.5, 0.5);
  const Trajectory guidance = curving_right();
  ASSERT_FALSE(check_tube(guidance, field, 0.3, -0.08).safe);
  auto r = make(GetParam());
  const Refinement out = r->refine({guidance, field, state_});
  ASSERT_TRUE(out.feasible) << GetParam() << ": " << out.brief_report();
  EXPECT_TRUE(check_tube(out.trajectory, field, 0.3, -0.08).safe);
  EXPECT_EQ(out.trajectory.size(), guidance.size());
  EXPECT_EQ(out.status, "feasible");
  // It follows the guidance better than standing still would (with lambda_s = 50 the safety
  // reward pulls it well away from the obstacle, so it is not the nearest feasible path).
  double error = 0, still = 0;
  for (std::size_t k = 0; k < guidance.size(); ++k) {
    error += std::pow(norm(out.trajectory.poses[k].position() - guidance.poses[k].position()), 2);
    still += std::pow(norm(guidance.poses[k].position()), 2);
  }
  EXPECT_LT(error, still) << out.brief_report();
}

TEST_P(SolverRefiners, ConcurrentSolvesFromTwoThreadsGiveTheSameAnswers) {
  // Parallel trials run two refiners at once. Ipopt's MUMPS is not thread-safe (without the
  // process-wide lock this crashed); every refiner must give what it gives alone.
  const test::HalfPlaneField field(-0.5, 0.5);
  const Trajectory guidance = curving_right();
  // Time limits (Ipopt's CPU time, NLopt's wall time) would make the answer depend on the
  // machine's speed and load (sanitizer builds hit them): only iteration and tolerance limits
  // may stop the solvers here.
  const std::string yaml = with_time_limit(GetParam(), "1000");
  const Refinement alone = make(yaml)->refine({guidance, field, state_});
  constexpr int kSolves = 6;  // per thread
  std::vector<Refinement> results(2 * kSolves);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      auto r = make(yaml);
      for (int i = 0; i < kSolves; ++i) {
        r->reset();
        results[static_cast<std::size_t>(t * kSolves + i)] = r->refine({guidance, field, state_});
      }
    });
  for (std::thread& t : threads) t.join();
  for (const Refinement& r : results) {
    EXPECT_EQ(r.feasible, alone.feasible);
    EXPECT_EQ(r.parameters, alone.parameters);
    ASSERT_EQ(r.trajectory.size(), alone.trajectory.size());
    for (std::size_t k = 0; k < r.trajectory.size(); ++k) EXPECT_EQ(r.trajectory.poses[k].y, alone.trajectory.poses[k].y);
  }
}

TEST_P(SolverRefiners, TimeLimitsDoNotBindWhereTheRunUsesBudgetsOnly) {
  // A simulated experiment without measured latency must not depend on the machine's speed:
  // a limit no solve could meet gives exactly the answer of an unlimited solve.
  const test::HalfPlaneField field(-0.5, 0.5);
  const Trajectory guidance = curving_right();
  const Refinement budgets = make(with_time_limit(GetParam(), "1e-12"), TimeLimits::kBudgetsOnly)->refine({guidance, field, state_});
  const Refinement unlimited = make(with_time_limit(GetParam(), "1000"))->refine({guidance, field, state_});
  EXPECT_EQ(budgets.feasible, unlimited.feasible);
  EXPECT_EQ(budgets.parameters, unlimited.parameters);
  EXPECT_EQ(budgets.message, unlimited.message);
  ASSERT_EQ(budgets.trajectory.size(), unlimited.trajectory.size());
  for (std::size_t k = 0; k < budgets.trajectory.size(); ++k) {
    EXPECT_EQ(budgets.trajectory.poses[k].x, unlimited.trajectory.poses[k].x);
    EXPECT_EQ(budgets.trajectory.poses[k].y, unlimited.trajectory.poses[k].y);
  }
}

TEST_P(SolverRefiners, BlockedEverywhereIsReportedInfeasible) {
  const UniformScoreField blocked(1.0);
  const Trajectory guidance = curving_right();
  auto r = make(GetParam());
  const Refinement out = r->refine({guidance, blocked, state_});
  EXPECT_FALSE(out.feasible) << out.brief_report();
  EXPECT_EQ(out.status, "infeasible");
  ASSERT_EQ(out.trajectory.size(), guidance.size());
  for (std::size_t k = 0; k < guidance.size(); ++k) EXPECT_DOUBLE_EQ(out.trajectory.poses[k].y, guidance.poses[k].y);
  // parameters and cost describe the trajectory returned (refinement.h): W = I for the scaling
  // refiners; none for ipopt's controls.
  if (GetParam().find("plugin: ipopt") != std::string::npos) {
    EXPECT_TRUE(out.parameters.empty());
    EXPECT_EQ(out.cost, 0.0);
  } else {
    EXPECT_EQ(out.parameters, (std::vector<double>{1.0, 1.0})) << out.brief_report();
  }
}

TEST_P(SolverRefiners, AlreadySafeGuidanceIsKept) {
  const UniformScoreField free(-1.0);
  const Trajectory guidance = curving_right();
  auto r = make(GetParam());
  const Refinement out = r->refine({guidance, free, state_});
  ASSERT_TRUE(out.feasible) << out.brief_report();
  for (std::size_t k = 0; k < guidance.size(); ++k) {
    EXPECT_NEAR(out.trajectory.poses[k].x, guidance.poses[k].x, 0.05) << k;
    EXPECT_NEAR(out.trajectory.poses[k].y, guidance.poses[k].y, 0.05) << k;
  }
}

// The scaling_nlp solvers alone (a suite of its own: TEST_F and TEST_P may not share a suite).
class ScalingNlpRefiner : public SolverRefiners {};

TEST_F(ScalingNlpRefiner, FindsTheNearestFeasibleScaling) {
  // The gradient solvers of J(W) (scaling_nlp) with the safety reward off, on an unclipped
  // half plane (score linear in y over the whole problem): the answer is the feasible scaling
  // nearest to the guidance. Golden value: a brute-force grid over W with the dense
  // independent check, computed here (tracking cost 100 dx^2 + 100 dy^2 + 50 dtheta^2).
  const test::HalfPlaneField field(-1.0, 5.0);
  const Trajectory guidance = curving_right();
  const double best = test::nearest_feasible_scaling(guidance, field);
  ASSERT_LT(best, 1e17);
  for (const char* solver : {"ipopt", "slsqp"}) {
    const std::string yaml = std::string("{plugin: scaling_nlp, solver: ") + solver +
                             ", safety_weight: 0, search_margin: 0, max_iterations: 200}";
    const Refinement out = make(yaml)->refine({guidance, field, state_});
    ASSERT_TRUE(out.feasible) << solver << ": " << out.brief_report();
    EXPECT_TRUE(check_tube(out.trajectory, field, 0.3, -0.08).safe) << solver;
    EXPECT_LE(test::scaling_tracking_cost(guidance, out.parameters[0], out.parameters[1]), best * 1.03)
        << solver << ": " << out.brief_report() << " grid optimum " << best;
  }
}

TEST_P(SolverRefiners, TheOldTimeLimitNamesAreRenamedToMaxSolveTime) {
  for (const char* old_name : {"max_time", "max_cpu_time"}) {
    std::string yaml = GetParam();
    yaml.insert(yaml.size() - 1, std::string(", ") + old_name + ": 0.5");
    try {
      make(yaml);
      ADD_FAILURE() << yaml << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string(old_name) + ": renamed: use 'max_solve_time'"), std::string::npos)
          << e.what();
    }
  }
}

TEST_P(SolverRefiners, AnEnforcedWallClockLimitEndsAnIpoptSolveAtItsFirstIteration) {
  if (GetParam().find("ipopt") == std::string::npos) GTEST_SKIP() << "NLopt's own maxtime (tested by NLopt)";
  // The deadline (1 ns after the lock is taken) has passed when Ipopt reports iteration 0.
  const test::HalfPlaneField field(-0.5, 0.5);
  const Refinement out = make(with_time_limit(GetParam(), "1e-9"))->refine({curving_right(), field, state_});
  // Every solve (each start) reports the time limit.
  std::size_t solves = 0, limited = 0;
  for (std::size_t at = out.message.find("status "); at != std::string::npos; at = out.message.find("status ", at + 1))
    ++solves;
  for (std::size_t at = out.message.find("(time limit)"); at != std::string::npos;
       at = out.message.find("(time limit)", at + 1))
    ++limited;
  EXPECT_GT(solves, 0u) << out.message;
  EXPECT_EQ(limited, solves) << out.message;
}

INSTANTIATE_TEST_SUITE_P(Solvers, SolverRefiners,
                         ::testing::Values("{plugin: nlopt, algorithm: cobyla}", "{plugin: nlopt, algorithm: isres}",
                                           "{plugin: nlopt, algorithm: direct_l}", "{plugin: ipopt}",
                                           "{plugin: scaling_nlp, solver: ipopt}", "{plugin: scaling_nlp, solver: slsqp}"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           const std::string& s = info.param;
                           if (s.find("scaling_nlp") != std::string::npos)
                             return "scaling_nlp_" + s.substr(s.find("solver: ") + 8, s.find('}') - s.find("solver: ") - 8);
                           if (s.find("ipopt") != std::string::npos) return std::string("ipopt");
                           return s.substr(s.find("algorithm: ") + 11, s.find('}') - s.find("algorithm: ") - 11);
                         });

}  // namespace
}  // namespace saferpath
