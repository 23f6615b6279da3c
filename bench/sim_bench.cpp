// Simulator costs: ray-cast rendering (96×96 and 640×480, RGB + depth) of a world with 50
// primitives, clearance queries, and a physics step of the simulated robot.
#include <cmath>
#include <random>

#include <benchmark/benchmark.h>

#include "saferpath/camera_model.h"
#include "saferpath/sim/camera_renderer.h"
#include "saferpath/sim/sim_robot.h"
#include "saferpath/sim/world.h"

namespace {

using namespace saferpath;
using namespace saferpath::sim;

CameraModel go2_camera() {
  CameraModel::Intrinsics k{58.3434, 58.3434, 48.4914, 47.4069, {-0.043, 0.042, 0.0007, -0.0016, 0.0}, 96, 96};
  return CameraModel(k, CameraModel::Mount{0.40, 0.08, 0.0, 0.1745});
}

// 50 primitives: 4 walls around a 12 m × 12 m room, 23 boxes and 23 cylinders inside it.
World fifty_primitives() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-5.5, 5.5), size(0.2, 0.8), yaw(-3.1, 3.1), height(0.3, 1.5);
  std::vector<Obstacle> obstacles;
  const Colour wall{215, 210, 195};
  obstacles.push_back(Obstacle::box({0, 6.05}, 12.2, 0.1, 0, 1.5, wall, Layer::kPrior));
  obstacles.push_back(Obstacle::box({0, -6.05}, 12.2, 0.1, 0, 1.5, wall, Layer::kPrior));
  obstacles.push_back(Obstacle::box({6.05, 0}, 0.1, 12.2, 0, 1.5, wall, Layer::kPrior));
  obstacles.push_back(Obstacle::box({-6.05, 0}, 0.1, 12.2, 0, 1.5, wall, Layer::kPrior));
  for (int i = 0; i < 23; ++i) {
    obstacles.push_back(Obstacle::box({pos(rng), pos(rng)}, size(rng), size(rng), yaw(rng), height(rng), {190, 70, 50},
                                      Layer::kUnseen));
    obstacles.push_back(
        Obstacle::cylinder({pos(rng), pos(rng)}, 0.5 * size(rng), height(rng), {60, 110, 170}, Layer::kUnseen));
  }
  return World({}, {}, obstacles);
}

// Camera poses on a circle through the room, looking along it.
Pose2 pose_at(int k) {
  const double a = 0.01 * k;
  return {3.0 * std::cos(a), 3.0 * std::sin(a), a + M_PI / 2};
}

void render_loop(benchmark::State& state, const CameraModel& camera) {
  const World world = fifty_primitives();
  const CameraRenderer renderer(camera);
  RenderedFrame frame;
  int k = 0;
  for (auto _ : state) {
    renderer.render(world, pose_at(k++), frame);
    benchmark::DoNotOptimize(frame.depth.data);
  }
  state.SetItemsProcessed(state.iterations());  // items/s = frames/s
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Render96x96(benchmark::State& state) { render_loop(state, go2_camera()); }
BENCHMARK(BM_Render96x96)->Unit(benchmark::kMicrosecond);

void BM_Render640x480(benchmark::State& state) { render_loop(state, go2_camera().resized(640, 480)); }
BENCHMARK(BM_Render640x480)->Unit(benchmark::kMillisecond);

void BM_PointClearance(benchmark::State& state) {
  const World world = fifty_primitives();
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> pos(-6.5, 6.5);
  std::vector<Point2> points(4096);
  for (Point2& p : points) p = {pos(rng), pos(rng)};
  double sink = 0;
  for (auto _ : state)
    for (const Point2& p : points) sink += world.clearance(p);
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(points.size()));
}
BENCHMARK(BM_PointClearance);

void BM_RectangleFootprintClearance(benchmark::State& state) {
  const World world = fifty_primitives();
  Footprint rect;
  rect.shape = Footprint::Shape::kRectangle;
  rect.length = 0.7;
  rect.width = 0.4;
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> pos(-6.5, 6.5), angle(-3, 3);
  std::vector<Pose2> poses(4096);
  for (Pose2& p : poses) p = {pos(rng), pos(rng), angle(rng)};
  double sink = 0;
  for (auto _ : state)
    for (const Pose2& p : poses) sink += world.footprint_clearance(p, rect);
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(poses.size()));
}
BENCHMARK(BM_RectangleFootprintClearance);

void BM_SimRobotStep(benchmark::State& state) {
  RobotDescription robot;
  robot.footprint.radius = 0.2;
  robot.max_linear_velocity = 0.5;
  robot.max_angular_velocity = 1.0;
  SimRobot sim(fifty_primitives(), robot, RobotState{{0.0, 0.0, 0.0}, 0.0, 0.0, 0.0});
  for (auto _ : state) sim.step({0.5, 0.3});  // circles, touching whatever is in the way
  benchmark::DoNotOptimize(sim.state().pose.x);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SimRobotStep);

}  // namespace

BENCHMARK_MAIN();
