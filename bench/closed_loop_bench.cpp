// Closed-loop speed: one whole trial of an experiment (render, every pipeline stage, the
// tracker, physics) per iteration, reported as simulated seconds per wall second.
//   taskset -c 1 build/bench/bench_closed_loop --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include "saferpath/experiment/experiment_spec.h"
#include "saferpath/experiment/trial.h"
#include "saferpath/logger.h"
#include "saferpath/plugin_registry.h"

namespace {

using namespace saferpath;

// Runs trial 0 of `method` in configs/experiments/<file>.
void closed_loop(benchmark::State& state, const char* file, const char* method) {
  PluginRegistry registry(Logger(LogLevel::kOff));
  const experiment::ExperimentDocument doc = experiment::load_experiment(
      std::string(SAFERPATH_SOURCE_DIR) + "/configs/experiments/" + file, {}, registry);
  std::size_t index = 0;
  while (index < doc.spec.methods.size() && doc.spec.methods[index].name != method) ++index;
  if (index == doc.spec.methods.size()) {
    state.SkipWithError("no such method");
    return;
  }
  double simulated = 0.0;
  int frames = 0;
  for (auto _ : state) {
    const experiment::TrialResult r = experiment::run_trial(doc.spec, index, 0, registry, Logger(LogLevel::kOff));
    simulated += r.record.time;
    frames += r.record.frames;
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["frames/s"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
}

void BM_SmokeCorridorSaferPath(benchmark::State& s) { closed_loop(s, "smoke_corridor.yaml", "saferpath"); }
BENCHMARK(BM_SmokeCorridorSaferPath)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_SmokeCorridorBaseline(benchmark::State& s) { closed_loop(s, "smoke_corridor.yaml", "baseline"); }
BENCHMARK(BM_SmokeCorridorBaseline)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_SceneBSaferPath(benchmark::State& s) { closed_loop(s, "paper/unseen_obstacles_b.yaml", "saferpath"); }
BENCHMARK(BM_SceneBSaferPath)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
