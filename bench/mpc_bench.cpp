// One `mpc` tracker solve, K = 10, dt = 0.1, per back end (NLopt SLSQP; Ipopt exact Hessian and
// limited-memory), cold (reset() before every solve) and warm (closed loop: every solve starts
// from the previous one shifted, the robot moving along a circle with step_unicycle). Each
// benchmark checks in the status which back end actually ran.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include "saferpath/config_validation.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/tracker.h"
#include "saferpath/unicycle.h"

namespace {

using namespace saferpath;

struct Setup {
  Setup() : registry(Logger(LogLevel::kOff)) {
    registry.load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
    robot.max_linear_velocity = 0.4;
    robot.max_angular_velocity = 1.0;
    const int n = 400;
    reference.frame = Frame::kOdom;
    for (int i = 0; i <= n; ++i) {
      const double a = -M_PI / 2 + 2.0 * M_PI * 0.95 * i / n;
      reference.poses.push_back({std::cos(a), 1.0 + std::sin(a), wrap_angle(a + M_PI / 2)});
    }
  }
  std::unique_ptr<Tracker> make(const std::string& yaml) {
    DiagnosticList d;
    const PluginBlock block = ParameterValidator(&registry).validate_plugin(
        ConfigLoader().load_string(yaml, "bench.yaml"), Tracker::kKind, "bench", d);
    d.throw_if_any();
    PluginContext ctx;
    ctx.robot = &robot;
    ctx.registry = &registry;
    ctx.logger = Logger(LogLevel::kOff);
    std::unique_ptr<Stage> s = registry.create(block, ctx);
    return std::unique_ptr<Tracker>(dynamic_cast<Tracker*>(s.release()));
  }
  PluginRegistry registry;
  RobotDescription robot;
  Trajectory reference;
};

Setup& setup() {
  static Setup s;
  return s;
}

void run(benchmark::State& state, const std::string& yaml, const std::string& backend, bool warm) {
  Setup& s = setup();
  std::unique_ptr<Tracker> tracker = s.make(yaml);
  RobotState robot;
  robot.pose = {0.0, -0.05, 0.05};
  const RobotState start = robot;
  int steps = 0;
  double iterations = 0.0;
  for (auto _ : state) {
    if (!warm) tracker->reset();
    const TrackerOutput out = tracker->track(s.reference, robot);
    if (!out.ok || out.status.find("(" + backend + ",") == std::string::npos) {
      state.SkipWithError(("expected back end " + backend + ", got: " + out.status).c_str());
      break;
    }
    // The status ends "..., <n> iterations)".
    const std::size_t last = out.status.rfind(", ");
    if (last != std::string::npos) iterations += std::atof(out.status.c_str() + last + 2);
    if (warm) {
      robot = step_unicycle(robot, out.command, s.robot, 0.1);
      if (++steps == 100) {  // stay on the circle's first ~4 m
        robot = start;
        steps = 0;
        tracker->reset();
      }
    }
    benchmark::DoNotOptimize(out.command);
  }
  // Solver iterations per solve (SLSQP: cost evaluations).
  state.counters["iterations_per_solve"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}

void BM_MpcSlsqpCold(benchmark::State& st) { run(st, "{plugin: mpc}", "slsqp", false); }
void BM_MpcSlsqpWarm(benchmark::State& st) { run(st, "{plugin: mpc}", "slsqp", true); }
void BM_MpcIpoptExactCold(benchmark::State& st) { run(st, "{plugin: mpc, backend: ipopt}", "ipopt-exact", false); }
void BM_MpcIpoptExactWarm(benchmark::State& st) { run(st, "{plugin: mpc, backend: ipopt}", "ipopt-exact", true); }
void BM_MpcIpoptLbfgsCold(benchmark::State& st) {
  run(st, "{plugin: mpc, backend: ipopt, ipopt_hessian: limited-memory}", "ipopt-lbfgs", false);
}
void BM_MpcIpoptLbfgsWarm(benchmark::State& st) {
  run(st, "{plugin: mpc, backend: ipopt, ipopt_hessian: limited-memory}", "ipopt-lbfgs", true);
}
BENCHMARK(BM_MpcSlsqpCold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcSlsqpWarm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcIpoptExactCold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcIpoptExactWarm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcIpoptLbfgsCold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MpcIpoptLbfgsWarm)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
