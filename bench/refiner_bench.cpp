// Refiners on TSM score fields of rendered scenes (floor + boxes, the Go2 camera):
//  - MP-SVES with the official settings (P=1, m=100, N=10, 6 waypoints; target <= 0.34 ms)
//    and the paper's (P=4, m=32, N=10, 8 waypoints; target <= 0.5 ms);
//  - every refiner formulation on the same 200 synthetic cases (MP-SVES; the control-horizon
//    Ipopt NLP as it was set up before and as set up fairly; J(W) with Ipopt and SLSQP), every
//    "feasible" output re-checked on a dense tube.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <random>

#include "../tests/plugins/tsm_test_support.h"
#include "build_plugins.h"
#include "saferpath/refiner.h"
#include "saferpath/traversability_mapper.h"
#include "saferpath/tube.h"

namespace {

using namespace saferpath;

const std::string kSource = SAFERPATH_SOURCE_DIR;

const PluginRegistry& registry() { return bench::build_plugins(); }

RobotDescription go2_robot() {
  RobotDescription r;
  r.name = "go2";
  r.width = 0.4;
  r.max_linear_velocity = 0.4;
  r.max_angular_velocity = 1.0;
  r.camera = test::scene_camera();
  return r;
}

struct Case {
  std::shared_ptr<const ScoreField> field;
  Trajectory guidance;
};

// A random scene (1-3 boxes ahead) and a random guidance of `waypoints` poses spaced 0.25 m.
Case make_case(std::mt19937_64& rng, int waypoints, TraversabilityMapper& tsm) {
  std::uniform_real_distribution<double> ahead(1.0, 2.2), side(-0.8, 0.8), width(0.2, 0.5), depth(0.2, 0.4),
      height(0.2, 0.5), turn(-0.3, 0.3);
  std::uniform_int_distribution<int> boxes(1, 3);
  test::Scene scene;
  scene.wall_x = 6.0;
  for (int b = boxes(rng); b > 0; --b) {
    const double x = ahead(rng), y = side(rng), w = width(rng);
    scene.boxes.push_back({x, x + depth(rng), y - w / 2, y + w / 2, height(rng)});
  }
  Observation obs;
  obs.depth = test::render(test::scene_camera(), scene).depth;
  obs.rgb = cv::Mat(96, 96, CV_8UC3, cv::Scalar(120, 120, 120));
  Case c;
  c.field = tsm.map(obs);
  std::vector<Point2> p{{0, 0}};
  double heading = 0.0;
  for (int k = 1; k < waypoints; ++k) {
    heading += turn(rng);
    p.push_back({p.back().x + 0.25 * std::cos(heading), p.back().y + 0.25 * std::sin(heading)});
  }
  // 0.25 m per waypoint at 0.3 m/s: timing the Go2 (max 0.4 m/s) can follow.
  c.guidance = Trajectory::from_points(p, 0.25 / 0.3, Frame::kRobot);
  return c;
}

std::unique_ptr<TraversabilityMapper> make_tsm(const RobotDescription& robot) {
  return test::make_plugin<TraversabilityMapper>(registry(), robot, "{plugin: tsm, depth: sim_depth}", 1);
}

// `mapper_yaml`: the mapper whose fields the cases get (a fresh one per case, so that a memory
// holds only its own case's frame).
void run_mp_sves(benchmark::State& state, const std::string& yaml, int waypoints,
                 const std::string& mapper_yaml = "{plugin: tsm, depth: sim_depth}") {
  const RobotDescription robot = go2_robot();
  auto refiner = test::make_plugin<Refiner>(registry(), robot, yaml, 1);
  std::mt19937_64 rng(5);
  std::vector<Case> cases;
  for (int i = 0; i < 16; ++i) {
    auto mapper = test::make_plugin<TraversabilityMapper>(registry(), robot, mapper_yaml, 1);
    cases.push_back(make_case(rng, waypoints, *mapper));
  }
  const RobotState s;
  std::size_t i = 0, feasible = 0, runs = 0;
  std::int64_t lookups = 0;
  for (auto _ : state) {
    const Case& c = cases[i++ % cases.size()];
    const Refinement r = refiner->refine({c.guidance, *c.field, s});
    feasible += r.feasible ? 1 : 0;
    lookups += r.evaluations;
    ++runs;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["feasible_rate"] = static_cast<double>(feasible) / static_cast<double>(runs);
  state.counters["lookups_per_solve"] = static_cast<double>(lookups) / static_cast<double>(runs);
}

void BM_MpSvesOfficialSettings(benchmark::State& state) {
  run_mp_sves(state, "{extends: " + kSource + "/configs/refiners/mp_sves_official.yaml}", 6);
}
BENCHMARK(BM_MpSvesOfficialSettings)->Unit(benchmark::kMicrosecond);

void BM_MpSvesPaperSettings(benchmark::State& state) {
  run_mp_sves(state, "{plugin: mp_sves, particles: 4, samples: 32, iterations: 10}", 8);
}
BENCHMARK(BM_MpSvesPaperSettings)->Unit(benchmark::kMicrosecond);

// The same over the `octomap` mapper's fused field (metric memory + TSM; target <= 1.5 ms).
void BM_MpSvesPaperSettingsOnMemoryField(benchmark::State& state) {
  run_mp_sves(state, "{plugin: mp_sves, particles: 4, samples: 32, iterations: 10}", 8,
              "{plugin: octomap, mapper: {plugin: tsm, depth: sim_depth}}");
}
BENCHMARK(BM_MpSvesPaperSettingsOnMemoryField)->Unit(benchmark::kMicrosecond);

// The same 200 cases for every formulation, one pass each (the counters are the result):
// feasible rate, "feasible" outputs that fail an independent dense re-check (robot width,
// delta = -0.08), time, iterations and look-ups per case. Cold starts (no warm start) so that
// every case is solved alone.
void run_200_cases(benchmark::State& state, const std::string& yaml) {
  const RobotDescription robot = go2_robot();
  auto tsm = make_tsm(robot);
  auto refiner = test::make_plugin<Refiner>(registry(), robot, yaml, 1);
  std::mt19937_64 rng(2024);
  std::vector<Case> cases;
  for (int i = 0; i < 200; ++i) cases.push_back(make_case(rng, 8, *tsm));
  const RobotState s;
  using Clock = std::chrono::steady_clock;
  for (auto _ : state) {
    double seconds = 0, iterations = 0, lookups = 0;
    int feasible = 0, recheck_failures = 0;
    for (const Case& c : cases) {
      const auto t0 = Clock::now();
      const Refinement r = refiner->refine({c.guidance, *c.field, s});
      seconds += std::chrono::duration<double>(Clock::now() - t0).count();
      iterations += r.iterations;
      lookups += static_cast<double>(r.evaluations);
      if (!r.feasible) continue;
      ++feasible;
      if (!check_tube(r.trajectory, *c.field, robot.width, -0.08).safe) ++recheck_failures;
    }
    state.counters["feasible_rate"] = feasible / 200.0;
    state.counters["recheck_failures"] = recheck_failures;
    state.counters["ms_per_case"] = 1e3 * seconds / 200.0;
    state.counters["iterations_per_case"] = iterations / 200.0;
    state.counters["lookups_per_case"] = lookups / 200.0;
  }
}
// MP-SVES at the paper's settings (the shipped method's refiner).
BENCHMARK_CAPTURE(run_200_cases, mp_sves, std::string("{plugin: mp_sves, warm_start: false}"))
    ->Name("BM_200Cases/mp_sves")->Iterations(1)->Unit(benchmark::kMillisecond);
// The paper's conventional baseline, as it was set up before the fair-comparison work: the
// guidance's controls as the only start, constraints at delta (no margin), only the final point.
BENCHMARK_CAPTURE(run_200_cases, ipopt_controls_unfair,
                  std::string("{plugin: ipopt, warm_start: false, start: guidance, search_margin: 0, verify_candidates: 0}"))
    ->Name("BM_200Cases/ipopt_controls_previous_setup")->Iterations(1)->Unit(benchmark::kMillisecond);
// The same NLP set up as fairly as MP-SVES: margin, candidate verification, guidance and stop starts.
BENCHMARK_CAPTURE(run_200_cases, ipopt_controls, std::string("{plugin: ipopt, warm_start: false}"))
    ->Name("BM_200Cases/ipopt_controls")->Iterations(1)->Unit(benchmark::kMillisecond);
// MP-SVES's own problem J(W) with gradient solvers, multi-started from its particle means.
BENCHMARK_CAPTURE(run_200_cases, scaling_ipopt, std::string("{plugin: scaling_nlp, solver: ipopt, warm_start: false}"))
    ->Name("BM_200Cases/scaling_nlp_ipopt")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run_200_cases, scaling_slsqp, std::string("{plugin: scaling_nlp, solver: slsqp, warm_start: false}"))
    ->Name("BM_200Cases/scaling_nlp_slsqp")->Iterations(1)->Unit(benchmark::kMillisecond);
// The gradient solvers on a Gaussian-smoothed field (sigma 0.1 m; answers checked on the real one).
BENCHMARK_CAPTURE(run_200_cases, ipopt_smoothed, std::string("{plugin: ipopt, warm_start: false, field_smoothing: 0.1}"))
    ->Name("BM_200Cases/ipopt_controls_smoothed")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run_200_cases, slsqp_smoothed,
                  std::string("{plugin: scaling_nlp, solver: slsqp, warm_start: false, field_smoothing: 0.1}"))
    ->Name("BM_200Cases/scaling_nlp_slsqp_smoothed")->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
