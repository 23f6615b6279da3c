// Per-forward time of each learned-model graph on both inference back ends in one run —
// OpenCV DNN on the ONNX graph (cv::setNumThreads) and libtorch on its TorchScript twin
// (torch_threads), on 1 thread and on all threads — plus NoMaD's whole step (encoder + 10 U-Net
// forwards + distance head) on each, and the effect of `sample_choice: safest` on synthetic
// obstacle fields. The torch rows need a build with libtorch and the .torchscript twins.
//
// Graphs come from $SAFERPATH_FULL_MODELS when set (full-size random-weight graphs made by
// `tools/export_onnx.py --random-weights --full-size`, e.g. /work/models-full), laid out as
// tests/fixtures/models: gnm/model.onnx, vint/model.onnx, nomad/{encoder,unet,dist}.onnx,
// depth_anything_v2/*.onnx (each size found). Otherwise the committed xtiny fixtures are used.
//   build/bench/bench_models --benchmark_min_time=2
//   SAFERPATH_FULL_MODELS=/work/models-full build/bench/bench_models
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include "../tests/plugins/analytic_fields.h"
#include "action_decoding.h"
#include "image_tensor.h"
#include "inference_session.h"
#include "nomad_model.h"
#include "onnx_graph_info.h"
#include "saferpath/tube.h"

namespace {

using namespace saferpath;
namespace fs = std::filesystem;

// A graph file and the tensors it is driven with: every declared input gets a fixed blob of
// seeded N(0, 1) values (0/1 for a goal mask, 9 for a timestep), every output is read.
struct Graph {
  std::string label;
  fs::path file;
  std::vector<std::pair<std::string, float>> fixed;  // inputs given a constant instead of noise
};

models::ModelSpec spec_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const models::GraphInterface g = models::read_graph_interface(bytes);
  models::ModelSpec spec{g.inputs, g.outputs};
  for (models::TensorDecl& o : spec.outputs) std::fill(o.shape.begin(), o.shape.end(), -1);
  return spec;
}

int thread_count(const benchmark::State& state) {
  return state.range(0) == 0 ? cv::getNumberOfCPUs() : static_cast<int>(state.range(0));
}

// The back end's options at the benchmark's thread count (OpenCV's threads set here); false
// with the benchmark skipped when the back end or the file it reads is missing.
bool prepare_backend(benchmark::State& state, models::Backend backend, const fs::path& onnx,
                     models::BackendOptions& options) {
  options = {backend, thread_count(state)};
  cv::setNumThreads(backend == models::Backend::kOpenCv ? thread_count(state) : 1);
  if (backend == models::Backend::kTorch && !models::torch_backend_available()) {
    state.SkipWithError("this build has no libtorch back end");
    return false;
  }
  const fs::path file = backend == models::Backend::kTorch ? fs::path(models::torchscript_path(onnx.string())) : onnx;
  if (!fs::exists(file)) {
    state.SkipWithError(("missing " + file.string()).c_str());
    return false;
  }
  return true;
}

void BM_Forward(benchmark::State& state, const Graph& graph, models::Backend backend) {
  models::BackendOptions options;
  if (!prepare_backend(state, backend, graph.file, options)) return;
  const models::ModelSpec spec = spec_of(graph.file);
  std::unique_ptr<models::InferenceSession> opened = models::open_session(graph.file.string(), spec, options);
  models::InferenceSession& session = *opened;
  std::mt19937 rng(1);
  std::normal_distribution<float> normal;
  for (std::size_t i = 0; i < spec.inputs.size(); ++i) {
    cv::Mat blob = models::zero_blob(session.input_shape(i));
    float value = 0.0f;
    bool constant = false;
    for (const auto& [name, v] : graph.fixed) {
      if (name != spec.inputs[i].name) continue;
      constant = true;
      value = v;
    }
    float* p = blob.ptr<float>();
    for (std::size_t k = 0; k < blob.total(); ++k) p[k] = constant ? value : normal(rng);
    session.set_input(i, blob);
  }
  session.forward();  // warm-up
  for (auto _ : state) benchmark::DoNotOptimize(session.forward().data());
  state.counters["threads"] = thread_count(state);
  state.SetLabel(graph.file.string());
}

// NoMaD's full-size (or fixture) shape, read from the graphs themselves.
nomad::NomadShape nomad_shape(const fs::path& folder) {
  const models::ModelSpec encoder = spec_of(folder / "encoder.onnx");
  const models::ModelSpec unet = spec_of(folder / "unet.onnx");
  nomad::NomadShape s;
  const auto& obs = encoder.inputs[0].name == "obs_img" ? encoder.inputs[0] : encoder.inputs[1];
  s.context = static_cast<std::size_t>(obs.shape[1] / 3 - 1);
  s.image = cv::Size(static_cast<int>(obs.shape[3]), static_cast<int>(obs.shape[2]));
  const auto& sample = unet.inputs[0].name == "sample" ? unet.inputs[0] : unet.inputs[1];
  s.samples = static_cast<std::size_t>(sample.shape[0]);
  s.waypoints = static_cast<std::size_t>(sample.shape[1]);
  return s;
}

cv::Mat noise_image(cv::Size size, int seed) {
  cv::Mat rgb(size, CV_8UC3);
  cv::RNG(static_cast<std::uint64_t>(seed)).fill(rgb, cv::RNG::UNIFORM, 0, 256);
  return rgb;
}

// One NoMaD action: the encoder (navigate: goal used, then the distance head; explore: goal
// masked), then the DDPM reverse process over S samples (10 U-Net forwards).
void BM_NomadStep(benchmark::State& state, const fs::path& folder, bool explore, models::Backend backend) {
  models::BackendOptions options;
  if (!prepare_backend(state, backend, folder / "unet.onnx", options)) return;
  const nomad::NomadShape shape = nomad_shape(folder);
  nomad::NomadModel model(folder.string(), shape, 10, options);
  std::vector<cv::Mat> frames;
  for (std::size_t i = 0; i <= shape.context; ++i)
    frames.push_back(
        models::image_planes(noise_image(shape.image, static_cast<int>(i)), shape.image, models::Resize::kArea));
  const cv::Mat stack = models::stack_planes(frames);
  const cv::Mat goal = models::image_planes(noise_image(shape.image, 99), shape.image, models::Resize::kArea);
  const auto step = [&] {
    const std::vector<float> cond = model.encode(stack, explore ? cv::Mat() : goal);
    if (!explore) benchmark::DoNotOptimize(model.distance(cond));
    nomad::SeededGaussian noise(7);
    benchmark::DoNotOptimize(model.sample(cond, noise).data());
  };
  step();  // warm-up: first-call allocations of either back end
  for (auto _ : state) step();
  state.counters["threads"] = thread_count(state);
  state.SetLabel(folder.string());
}

// How often the trajectory handed to the refiner is safe (its dense tube, width 0.3 m, scores
// <= 0 everywhere) with `first` and with `safest`, over random disc obstacles in front of the
// robot (centre x in [0.5, 2.5] m, y in [-0.8, 0.8] m, radius from range(1) to range(2) cm) and
// NoMaD samples of random frames (goal masked; metric scale 0.5 m). Counters: safe_first,
// safe_safest (fractions of the trials), first_unsafe (trials where sample 0 is unsafe) and
// rescued (the fraction of those where the safest sample is safe). `safest` is safe exactly
// when some sample is.
void BM_NomadSampleChoice(benchmark::State& state, const fs::path& folder) {
  if (!fs::exists(folder / "encoder.onnx")) {
    state.SkipWithError(("missing " + folder.string() + "/encoder.onnx").c_str());
    return;
  }
  cv::setNumThreads(1);
  const nomad::NomadShape shape = nomad_shape(folder);
  nomad::NomadModel model(folder.string(), shape);
  const int trials = static_cast<int>(state.range(0));
  int safe_first = 0, safe_safest = 0, unsafe_first = 0, rescued = 0;
  for (auto _ : state) {
    safe_first = safe_safest = unsafe_first = rescued = 0;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> x(0.5, 2.5), y(-0.8, 0.8),
        r(0.01 * static_cast<double>(state.range(1)), 0.01 * static_cast<double>(state.range(2)));
    for (int trial = 0; trial < trials; ++trial) {
      std::vector<cv::Mat> frames;
      for (std::size_t i = 0; i <= shape.context; ++i)
        frames.push_back(models::image_planes(noise_image(shape.image, 1000 * trial + static_cast<int>(i)), shape.image,
                                              models::Resize::kArea));
      const std::vector<float> cond = model.encode(models::stack_planes(frames), cv::Mat());
      nomad::SeededGaussian noise(static_cast<std::uint64_t>(trial) + 1);
      const std::vector<float> actions = model.sample(cond, noise);
      std::vector<Trajectory> samples;
      for (std::size_t k = 0; k < shape.samples; ++k)
        samples.push_back(models::to_metric(
            models::decode_nomad(actions.data() + 2 * shape.waypoints * k, shape.waypoints, {}), 0.5, 1.0));
      const test::DiscField field({x(rng), y(rng)}, r(rng), 0.3);
      const bool first_ok = check_tube(samples[0], field, 0.3, 0.0).safe;
      const int best = safest_trajectory(samples, field, 0.3);
      const bool best_ok = best >= 0 && check_tube(samples[static_cast<std::size_t>(best)], field, 0.3, 0.0).safe;
      safe_first += first_ok;
      safe_safest += best_ok;
      if (!first_ok) {
        ++unsafe_first;
        rescued += best_ok;
      }
    }
  }
  state.counters["safe_first"] = static_cast<double>(safe_first) / trials;
  state.counters["safe_safest"] = static_cast<double>(safe_safest) / trials;
  state.counters["first_unsafe"] = unsafe_first;
  state.counters["rescued"] = unsafe_first > 0 ? static_cast<double>(rescued) / unsafe_first : 0.0;
  state.SetLabel(folder.string());
}

}  // namespace

int main(int argc, char** argv) {
  const char* env = std::getenv("SAFERPATH_FULL_MODELS");
  const fs::path fixtures = fs::path(SAFERPATH_SOURCE_DIR) / "tests/fixtures/models";
  fs::path root = fixtures;
  if (env != nullptr && *env != '\0') {
    root = env;
    if (!fs::is_directory(root))
      std::cerr << "bench_models: SAFERPATH_FULL_MODELS=" << root.string()
                << " is not a folder; its benchmarks are skipped (make the graphs with "
                   "tools/export_onnx.py --random-weights --full-size)\n";
  } else {
    std::cerr << "bench_models: SAFERPATH_FULL_MODELS is not set: timing the xtiny fixtures in " << root.string()
              << " (full-size graphs: tools/export_onnx.py --random-weights --full-size, then set "
                 "SAFERPATH_FULL_MODELS)\n";
  }
  std::vector<Graph> graphs = {
      {"gnm", root / "gnm/model.onnx", {}},
      {"vint", root / "vint/model.onnx", {}},
      {"nomad_encoder_navigate", root / "nomad/encoder.onnx", {{"goal_mask", 0.0f}}},
      {"nomad_encoder_explore", root / "nomad/encoder.onnx", {{"goal_mask", 1.0f}}},
      {"nomad_unet", root / "nomad/unet.onnx", {{"timestep", 9.0f}}},
      {"nomad_dist", root / "nomad/dist.onnx", {}},
  };
  std::error_code ec;
  std::vector<fs::path> depth_files;
  for (const auto& e : fs::directory_iterator(root / "depth_anything_v2", ec))
    if (e.path().extension() == ".onnx") depth_files.push_back(e.path());
  std::sort(depth_files.begin(), depth_files.end());
  if (depth_files.empty()) depth_files.push_back(root / "depth_anything_v2/model.onnx");
  for (const fs::path& f : depth_files) graphs.push_back({"depth_anything_v2/" + f.stem().string(), f, {}});

  const std::pair<const char*, models::Backend> backends[] = {{"opencv", models::Backend::kOpenCv},
                                                              {"torch", models::Backend::kTorch}};
  for (const Graph& g : graphs)
    for (const auto& [name, backend] : backends)
      benchmark::RegisterBenchmark(("Forward/" + g.label + "/" + name).c_str(),
                                   [g, backend = backend](benchmark::State& s) { BM_Forward(s, g, backend); })
          ->Arg(1)
          ->Arg(0)  // 0 = every CPU
          ->ArgName("threads")
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
  for (bool explore : {false, true})
    for (const auto& [name, backend] : backends)
      benchmark::RegisterBenchmark((std::string(explore ? "NomadStep/explore/" : "NomadStep/navigate/") + name).c_str(),
                                   [root, explore, backend = backend](benchmark::State& s) {
                                     BM_NomadStep(s, root / "nomad", explore, backend);
                                   })
          ->Arg(1)
          ->Arg(0)
          ->ArgName("threads")
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
  benchmark::RegisterBenchmark("NomadSampleChoice",
                               [fixtures](benchmark::State& s) { BM_NomadSampleChoice(s, fixtures / "nomad"); })
      ->Args({200, 15, 40})
      ->Args({200, 40, 100})
      ->ArgNames({"trials", "min_radius_cm", "max_radius_cm"})
      ->Iterations(1)
      ->Unit(benchmark::kMillisecond);

  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
