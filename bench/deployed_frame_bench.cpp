// A whole deployed NoMaD frame through the pipeline, as configs/pipelines/nomad.yaml runs it on a
// robot: Depth-Anything-V2 -> TSM, NoMaD (8 samples x 10 DDPM steps, exploring: no topomap),
// the safest sample, MP-SVES, the Emergency Indicator — on each inference back end, with the
// mapper after the guidance or beside it (pipeline.concurrent_mapper). The MPC runs at the
// control rate, not per frame, and is not timed here.
//
// Needs the full-size random-weight graphs and their TorchScript twins in $SAFERPATH_FULL_MODELS
// (tools/export_onnx.py all --random-weights --full-size --depth-size 196 --depth-size 266 --out DIR):
// nomad/{encoder,unet,dist}.{onnx,torchscript}, depth_anything_v2/model_<S>x<S>.{onnx,torchscript}.
//   SAFERPATH_FULL_MODELS=/work/models-full build/bench/bench_deployed_frame --benchmark_min_time=5
// Counters: the per-stage medians of the frames timed (guidance, mapper, refiner, supervisor).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include "build_plugins.h"
#include "saferpath/config_node.h"
#include "saferpath/config_schemas.h"
#include "saferpath/config_validation.h"
#include "saferpath/pipeline.h"

namespace {

using namespace saferpath;
namespace fs = std::filesystem;

fs::path full_models() {
  const char* env = std::getenv("SAFERPATH_FULL_MODELS");
  return env != nullptr ? fs::path(env) : fs::path();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// range(0): Depth-Anything input side; range(1): 0 opencv, 1 torch; range(2): 1 = concurrent mapper.
void BM_DeployedNomadFrame(benchmark::State& state) {
  const fs::path root = full_models();
  const int side = static_cast<int>(state.range(0));
  const std::string backend = state.range(1) == 1 ? "torch" : "opencv";
  const std::string ext = state.range(1) == 1 ? ".torchscript" : ".onnx";
  const fs::path depth =
      root / "depth_anything_v2" / ("model_" + std::to_string(side) + "x" + std::to_string(side) + ".onnx");
  for (const fs::path& f : {root / "nomad/encoder.onnx", depth}) {
    const fs::path needed = fs::path(f).replace_extension(ext);
    if (root.empty() || !fs::exists(needed)) {
      state.SkipWithError(
          ("missing " + needed.string() + " (set SAFERPATH_FULL_MODELS; see the file comment)").c_str());
      return;
    }
  }
  cv::setNumThreads(1);
  const std::string file = std::string(SAFERPATH_SOURCE_DIR) + "/configs/pipelines/nomad.yaml";
  ConfigNode tree = ConfigLoader().load_file(file);
  ConfigLoader::apply_overrides(
      tree, {"pipeline.guidance.mode=explore", "pipeline.guidance.model_dir=" + (root / "nomad").string(),
             "pipeline.guidance.backend=" + backend, "pipeline.mapper.depth.model=" + depth.string(),
             "pipeline.mapper.depth.input_size=" + std::to_string(side), "pipeline.mapper.depth.backend=" + backend,
             std::string("pipeline.concurrent_mapper=") + (state.range(2) == 1 ? "true" : "false"), "log_level=off"});
  const PluginRegistry& registry = bench::build_plugins();
  const Parameters p = ParameterValidator(&registry).validate_or_throw(tree, pipeline_document_schema());
  Pipeline pipeline(p.get_section("pipeline"), RobotDescription::from_parameters(p.get_section("robot")), registry,
                    Logger(LogLevel::kOff), 1);
  Observation o;
  o.rgb = cv::Mat(96, 96, CV_8UC3);
  cv::RNG(3).fill(o.rgb, cv::RNG::UNIFORM, 0, 256);
  std::array<std::vector<double>, kPipelineStageCount> seconds;
  for (int warm = 0; warm < 5; ++warm) pipeline.on_frame(o);  // the context queue fills
  for (auto _ : state) {
    o.sequence += 1;
    o.time += 0.25;
    const FrameReport& r = pipeline.on_frame(o);
    if (r.stage_failed) {
      state.SkipWithError(r.failure.c_str());
      return;
    }
    for (std::size_t k = 0; k < kPipelineStageCount; ++k) seconds[k].push_back(r.seconds[k]);
  }
  const char* names[] = {"guidance_ms", "mapper_ms", "refiner_ms", "supervisor_ms"};
  for (std::size_t k = 0; k < 4; ++k) state.counters[names[k]] = 1e3 * median(seconds[k]);
}
BENCHMARK(BM_DeployedNomadFrame)
    ->ArgsProduct({{196, 266}, {0, 1}, {0, 1}})
    ->ArgNames({"depth_side", "torch", "concurrent"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
