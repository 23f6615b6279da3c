// `octomap` mapper costs, one thread (issue "Metric memory with OctoMap"):
//  - the memory update of one frame (depth scan + ray-cleared insertion + distance transform
//    update + the frame's snapshot) at 96x96 and 640x480, 5 cm voxels, 4 m range, the robot
//    driving through a box field (target <= 5 ms at 96x96);
//  - the same from the visual scan of a 96x96 score image (ground-projection source);
//  - the whole plugin (tsm on sim_depth + memory) through the registry, beside the tsm alone;
//  - score look-ups of the fused field per point, beside the tsm field's (target <= 100 ns).
// Run: taskset -c 1 build/bench/bench_octomap
#include <benchmark/benchmark.h>

#include <chrono>
#include <random>
#include <vector>

#include "../tests/plugins/tsm_test_support.h"
#include "build_plugins.h"
#include "memory_parameters.h"
#include "occupancy_memory.h"
#include "saferpath/traversability_mapper.h"
#include "scan_sources.h"

namespace {

using namespace saferpath;

const PluginRegistry& registry() { return bench::build_plugins(); }

// Frames of a drive along odometry +x through a field of boxes (odometry frame), 0.05 m apart.
struct Drive {
  std::vector<cv::Mat> depth;
  std::vector<Pose2> poses;
};

Drive make_drive(const CameraModel& camera, int frames) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(0.5, 8.0), y(-2.0, 2.0), size(0.2, 0.5), height(0.2, 0.6);
  std::vector<test::Box> boxes;
  for (int i = 0; i < 14; ++i) {
    const double bx = x(rng), by = y(rng), s = size(rng);
    if (std::abs(by) < 0.4) continue;  // keep the drive's lane open
    boxes.push_back({bx, bx + s, by, by + s, height(rng)});
  }
  Drive d;
  for (int f = 0; f < frames; ++f) {
    const double px = 0.05 * f;
    test::Scene scene;
    scene.wall_x = 9.0 - px;
    for (const test::Box& b : boxes) scene.boxes.push_back({b.x0 - px, b.x1 - px, b.y0, b.y1, b.height});
    d.depth.push_back(test::render(camera, scene).depth);
    d.poses.push_back({px, 0.0, 0.0});
  }
  return d;
}

// Frame f of the drive as the pipeline would hand it over (grey RGB: the mappers read depth).
Observation observation_of(const Drive& drive, std::size_t f) {
  Observation o;
  o.sequence = f;
  o.depth = drive.depth[f];
  o.rgb = cv::Mat(o.depth.size(), CV_8UC3, cv::Scalar(100, 100, 100));
  o.state.pose = drive.poses[f];
  return o;
}

void BM_OctomapDepthUpdate(benchmark::State& state) {
  cv::setNumThreads(1);
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const int stride = static_cast<int>(state.range(2));
  const bool planar = state.range(3) != 0;
  const CameraModel camera = test::scene_camera(width, height);
  const Drive drive = make_drive(camera, 40);
  octomap_memory::MemorySettings settings = octomap_memory::memory_defaults();  // 5 cm voxels, 4 m range, 16 m window
  settings.planar = planar;
  octomap_memory::OccupancyMemory memory(settings);
  octomap_memory::DepthScanner scanner(camera, stride, settings.band_min, settings.band_max, settings.max_range,
                                       planar ? std::optional<double>(memory.planar_height()) : std::nullopt);
  std::size_t i = 0;
  double scan_s = 0, insert_s = 0, snapshot_s = 0;
  using clock = std::chrono::steady_clock;
  for (auto _ : state) {
    const std::size_t f = i++ % drive.poses.size();
    if (f == 0) memory.clear();  // start the drive over (also rebuilds the window)
    const auto t0 = clock::now();
    const octomap_memory::Scan scan = scanner.scan(drive.depth[f], drive.poses[f]);
    const auto t1 = clock::now();
    memory.insert(scan.origin, scan.hits, scan.free_ends);
    const auto t2 = clock::now();
    const octomap_memory::MetricGrid grid = memory.snapshot(drive.poses[f].position());
    const auto t3 = clock::now();
    scan_s += std::chrono::duration<double>(t1 - t0).count();
    insert_s += std::chrono::duration<double>(t2 - t1).count();
    snapshot_s += std::chrono::duration<double>(t3 - t2).count();
    benchmark::DoNotOptimize(grid.score.data);
  }
  const double n = static_cast<double>(i);
  state.counters["scan_ms"] = 1e3 * scan_s / n;
  state.counters["insert_ms"] = 1e3 * insert_s / n;
  state.counters["distances_ms"] = 1e3 * snapshot_s / n;
  state.counters["rays"] = static_cast<double>(((width - stride / 2 + stride - 1) / stride) * ((height - stride / 2 + stride - 1) / stride));
}
// Arguments: width, height, pixel stride, planar (1) or volumetric (0).
BENCHMARK(BM_OctomapDepthUpdate)
    ->ArgNames({"w", "h", "stride", "planar"})
    ->Args({96, 96, 1, 1})->Args({640, 480, 1, 1})->Args({640, 480, 4, 1})
    ->Args({96, 96, 2, 0})->Args({640, 480, 8, 0})
    ->Unit(benchmark::kMicrosecond);

void BM_OctomapGroundProjectionUpdate(benchmark::State& state) {
  cv::setNumThreads(1);
  const CameraModel camera = test::scene_camera();
  const Drive drive = make_drive(camera, 40);
  RobotDescription robot;
  robot.camera = camera;
  auto tsm = test::make_plugin<TraversabilityMapper>(registry(), robot, "{plugin: tsm, depth: sim_depth}", 1);
  std::vector<cv::Mat> images;
  for (std::size_t f = 0; f < drive.depth.size(); ++f) images.push_back(tsm->map(observation_of(drive, f))->image());
  const octomap_memory::MemorySettings settings = octomap_memory::memory_defaults();
  octomap_memory::OccupancyMemory memory(settings);
  octomap_memory::GroundBoundaryScanner scanner(camera, memory.planar_height(), settings.max_range);
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t f = i++ % drive.poses.size();
    if (f == 0) memory.clear();
    const octomap_memory::Scan scan = scanner.scan(images[f], drive.poses[f]);
    memory.insert(scan.origin, scan.hits, scan.free_ends);
    const octomap_memory::MetricGrid grid = memory.snapshot(drive.poses[f].position());
    benchmark::DoNotOptimize(grid.score.data);
  }
}
BENCHMARK(BM_OctomapGroundProjectionUpdate)->Unit(benchmark::kMicrosecond);

// The whole mapper per frame through the registry: `tsm` alone and `octomap` around it.
void run_mapper(benchmark::State& state, const std::string& yaml) {
  cv::setNumThreads(1);
  RobotDescription robot;
  robot.camera = test::scene_camera();
  const Drive drive = make_drive(robot.camera, 40);
  auto mapper = test::make_plugin<TraversabilityMapper>(registry(), robot, yaml, 1);
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t f = i++ % drive.poses.size();
    if (f == 0) mapper->reset();
    benchmark::DoNotOptimize(mapper->map(observation_of(drive, f)).get());
  }
}
void BM_MapperTsm(benchmark::State& state) { run_mapper(state, "{plugin: tsm, depth: sim_depth}"); }
BENCHMARK(BM_MapperTsm)->Unit(benchmark::kMicrosecond);
void BM_MapperOctomap(benchmark::State& state) {
  run_mapper(state, "{plugin: octomap, mapper: {plugin: tsm, depth: sim_depth}}");
}
BENCHMARK(BM_MapperOctomap)->Unit(benchmark::kMicrosecond);

// Batch score() over 4096 points within 3 m around the robot, after 20 frames of the drive.
void run_look_up(benchmark::State& state, const std::string& yaml) {
  cv::setNumThreads(1);
  RobotDescription robot;
  robot.camera = test::scene_camera();
  const Drive drive = make_drive(robot.camera, 20);
  auto mapper = test::make_plugin<TraversabilityMapper>(registry(), robot, yaml, 1);
  std::shared_ptr<const ScoreField> field;
  for (std::size_t f = 0; f < drive.poses.size(); ++f) field = mapper->map(observation_of(drive, f));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(-0.5, 3.0), y(-1.5, 1.5);
  std::vector<Point2> points(4096);
  for (Point2& p : points) p = {x(rng), y(rng)};
  std::vector<double> scores(points.size());
  for (auto _ : state) {
    field->score(points.data(), points.size(), scores.data());
    benchmark::DoNotOptimize(scores.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(points.size()));
  state.counters["ns_per_point"] = benchmark::Counter(static_cast<double>(state.iterations() * points.size()) * 1e-9,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
void BM_LookUpTsm(benchmark::State& state) { run_look_up(state, "{plugin: tsm, depth: sim_depth}"); }
BENCHMARK(BM_LookUpTsm)->Unit(benchmark::kMicrosecond);
void BM_LookUpOctomap(benchmark::State& state) {
  run_look_up(state, "{plugin: octomap, mapper: {plugin: tsm, depth: sim_depth}}");
}
BENCHMARK(BM_LookUpOctomap)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
