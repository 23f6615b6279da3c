// Core costs that every refiner and pipeline pays: ground-point projection through the
// camera model (the inner loop of a score-field look-up) and the pipeline's own overhead
// per frame and per control tick with the minimal plugins.
#include <benchmark/benchmark.h>

#include <random>

#include "saferpath/camera_model.h"
#include "saferpath/config_schemas.h"
#include "saferpath/config_validation.h"
#include "saferpath/pipeline.h"
#include "saferpath/plugin_registry.h"

namespace {

using namespace saferpath;

CameraModel go2_camera() {
  CameraModel::Intrinsics k{58.3434, 58.3434, 48.4914, 47.4069, {-0.043, 0.042, 0.0007, -0.0016, 0.0}, 96, 96};
  return CameraModel(k, CameraModel::Mount{0.40, 0.08, 0.0, 0.1745});
}

void BM_ProjectGround(benchmark::State& state) {
  const CameraModel cam = go2_camera();
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> fwd(0.5, 4.0), lat(-1.5, 1.5);
  std::vector<Point2> points(4096);
  for (Point2& p : points) p = {fwd(rng), lat(rng)};
  double sink = 0;
  for (auto _ : state) {
    for (const Point2& p : points) {
      const auto px = cam.project_ground(p);
      sink += px ? px->u + px->v : 0.0;
    }
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(points.size()));
}
BENCHMARK(BM_ProjectGround);

void BM_Backproject(benchmark::State& state) {
  const CameraModel cam = go2_camera();
  double sink = 0;
  int v = 60;
  for (auto _ : state) {
    const auto g = cam.backproject({48.0, static_cast<double>(v)});
    sink += g ? g->x : 0.0;
    v = v == 95 ? 60 : v + 1;
  }
  benchmark::DoNotOptimize(sink);
}
BENCHMARK(BM_Backproject);

class MinimalPipeline {
 public:
  MinimalPipeline() : registry_(Logger(LogLevel::kOff)) {
    registry_.load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
    const Parameters p = ParameterValidator(&registry_).validate_or_throw(
        ConfigLoader().load_file(std::string(SAFERPATH_SOURCE_DIR) + "/configs/pipelines/minimal.yaml"),
        pipeline_document_schema());
    pipeline_ = std::make_unique<Pipeline>(p.get_section("pipeline"), RobotDescription::from_parameters(p.get_section("robot")),
                                           registry_, Logger(LogLevel::kOff), 1);
  }
  Pipeline& operator*() { return *pipeline_; }

 private:
  PluginRegistry registry_;
  std::unique_ptr<Pipeline> pipeline_;
};

void BM_PipelineFrameMinimal(benchmark::State& state) {
  MinimalPipeline pipeline;
  Observation obs;
  for (auto _ : state) {
    benchmark::DoNotOptimize((*pipeline).on_frame(obs).decision.action);
    ++obs.sequence;
  }
}
BENCHMARK(BM_PipelineFrameMinimal);

void BM_PipelineControlTickPd(benchmark::State& state) {
  MinimalPipeline pipeline;
  (*pipeline).on_frame(Observation{});
  RobotState s;
  for (auto _ : state) benchmark::DoNotOptimize((*pipeline).on_control(s).command.v);
}
BENCHMARK(BM_PipelineControlTickPd);

}  // namespace

BENCHMARK_MAIN();
