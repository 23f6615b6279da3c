// TSM costs, one thread: the image stages (preliminary map + refinement + signed score) at
// 96x96 and 640x480, the whole mapper (with sim_depth) through the registry, and batch
// score-field look-ups. Targets (issue 3): 96x96 <= 0.05 ms, 640x480 <= 3 ms.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "free_space_classifier.h"
#include "free_space_refinement.h"
#include "saferpath/camera_model.h"
#include "signed_score.h"
#include "tsm_score_field.h"
#include "tsm_parameters.h"

namespace {

using namespace saferpath;

CameraModel go2_camera(int width, int height) {
  CameraModel::Intrinsics k{58.3434, 58.3434, 48.4914, 47.4069, {-0.043, 0.042, 0.0007, -0.0016, 0.0}, 96, 96};
  const CameraModel cam(k, CameraModel::Mount{0.40, 0.08, 0.0, 0.1745});
  return (width == 96 && height == 96) ? cam : cam.resized(width, height);
}

// Disparity of a floor (1 / depth along the optical axis, exact for the pitched pinhole),
// a box and a far wall, with a little noise: the same structure at every resolution.
cv::Mat synthetic_disparity(int width, int height) {
  const CameraModel cam = go2_camera(width, height);
  cv::Mat d(height, width, CV_32FC1);
  cv::RNG rng(1);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const auto g = cam.backproject({static_cast<double>(u), static_cast<double>(v)});
      double value = 1.0 / 6.0;  // wall
      if (g && g->x < 6.0) value = 1.0 / std::max(0.3, g->x);
      if (u > width * 0.4 && u < width * 0.6 && v > height * 0.45 && v < height * 0.6) value = 1.0 / 1.5;  // box
      d.at<float>(v, u) = static_cast<float>(value / 3.4 + rng.gaussian(0.005));
    }
  return d;
}

// Binary map + refinement + signed score, with buffers reused between frames.
void BM_TsmImageStages(benchmark::State& state) {
  cv::setNumThreads(1);
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const cv::Mat disparity = synthetic_disparity(width, height);
  tsm::FreeSpaceClassifier classifier{tsm::classifier_defaults()};
  tsm::FreeSpaceRefinement refinement{tsm::refinement_defaults()};
  tsm::SignedScore signed_score{tsm::score_defaults()};
  cv::Mat free_mask, score;
  for (auto _ : state) {
    classifier.classify(disparity, free_mask);
    refinement.refine(classifier, free_mask);
    signed_score.compute(free_mask, score);
    benchmark::DoNotOptimize(score.data);
  }
}
BENCHMARK(BM_TsmImageStages)->Args({96, 96})->Args({640, 480})->Unit(benchmark::kMicrosecond);

// The same without the refinement (the official pipeline's work).
void BM_TsmImageStagesUnrefined(benchmark::State& state) {
  cv::setNumThreads(1);
  const int width = static_cast<int>(state.range(0)), height = static_cast<int>(state.range(1));
  const cv::Mat disparity = synthetic_disparity(width, height);
  tsm::FreeSpaceClassifier classifier{tsm::classifier_defaults()};
  tsm::SignedScore signed_score{tsm::score_defaults()};
  cv::Mat free_mask, score;
  for (auto _ : state) {
    classifier.classify(disparity, free_mask);
    signed_score.compute(free_mask, score);
    benchmark::DoNotOptimize(score.data);
  }
}
BENCHMARK(BM_TsmImageStagesUnrefined)->Args({96, 96})->Args({640, 480})->Unit(benchmark::kMicrosecond);

// Batch score() and score_with_gradient() over 4096 ground points ahead of the robot.
template <bool kGradient>
void BM_TsmFieldLookUp(benchmark::State& state) {
  cv::setNumThreads(1);
  const cv::Mat disparity = synthetic_disparity(96, 96);
  tsm::FreeSpaceClassifier classifier{tsm::classifier_defaults()};
  tsm::FreeSpaceRefinement refinement{tsm::refinement_defaults()};
  tsm::SignedScore signed_score{tsm::score_defaults()};
  cv::Mat free_mask, score;
  classifier.classify(disparity, free_mask);
  refinement.refine(classifier, free_mask);
  signed_score.compute(free_mask, score);
  const tsm::TsmScoreField field(score, go2_camera(96, 96), tsm::ViewPolicy{}, "bench");
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> fwd(0.0, 4.0), lat(-1.5, 1.5);
  std::vector<Point2> points(4096);
  for (Point2& p : points) p = {fwd(rng), lat(rng)};
  std::vector<double> scores(points.size());
  std::vector<Point2> gradients(points.size());
  for (auto _ : state) {
    if constexpr (kGradient)
      field.score_with_gradient(points.data(), points.size(), scores.data(), gradients.data());
    else
      field.score(points.data(), points.size(), scores.data());
    benchmark::DoNotOptimize(scores.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(points.size()));
}
BENCHMARK(BM_TsmFieldLookUp<false>)->Name("BM_TsmFieldScore");
BENCHMARK(BM_TsmFieldLookUp<true>)->Name("BM_TsmFieldScoreWithGradient");

}  // namespace

BENCHMARK_MAIN();
