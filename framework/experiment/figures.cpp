#include "saferpath/experiment/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "saferpath/frame_overlay.h"
#include "saferpath/sim/world.h"

namespace saferpath::experiment {

void write_paths_figure(const ExperimentSpec& spec, const std::string& method, const std::vector<TrialRecord>& records,
                        const std::string& path) {
  const sim::World world = sim::World::from_parameters(spec.scene, trial_seed(spec.seed, 0));
  Bounds2 b = world.bounds();
  b = b.united({spec.start.position(), spec.start.position()});
  if (spec.has_goal) b = b.united({spec.goal, spec.goal});
  for (const TrialRecord& r : records)
    for (const Point2& p : r.path) b = b.united({p, p});
  const double margin = 0.5;
  const double w_m = b.max.x - b.min.x + 2 * margin, h_m = b.max.y - b.min.y + 2 * margin;
  const double scale = std::min(1200.0 / w_m, 900.0 / h_m);  // pixels per metre
  const int W = std::max(64, static_cast<int>(w_m * scale)), H = std::max(64, static_cast<int>(h_m * scale));
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(245, 245, 245));
  const auto px = [&](Point2 p) {
    return cv::Point(static_cast<int>((p.x - b.min.x + margin) * scale), static_cast<int>((b.max.y + margin - p.y) * scale));
  };
  // Obstacles: sample their outlines through the world's exact clearance (no shape code here).
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const Point2 p{b.min.x - margin + (u + 0.5) / scale, b.max.y + margin - (v + 0.5) / scale};
      if (world.clearance(p, sim::LayerSet::only(sim::Layer::kPrior)) <= 0) img.at<cv::Vec3b>(v, u) = {70, 70, 70};
      else if (world.clearance(p, sim::LayerSet::only(sim::Layer::kUnseen)) <= 0) img.at<cv::Vec3b>(v, u) = {150, 150, 200};
    }
  for (const TrialRecord& r : records) {
    if (r.method != method) continue;
    const cv::Scalar colour = r.success ? cv::Scalar(60, 160, 60) : cv::Scalar(50, 50, 210);  // BGR
    for (std::size_t i = 1; i < r.path.size(); ++i) cv::line(img, px(r.path[i - 1]), px(r.path[i]), colour, 2, cv::LINE_AA);
    for (const Point2& c : r.collision_points) cv::drawMarker(img, px(c), cv::Scalar(0, 0, 0), cv::MARKER_TILTED_CROSS, 12, 2);
  }
  cv::circle(img, px(spec.start.position()), 6, cv::Scalar(200, 120, 0), -1, cv::LINE_AA);
  if (spec.has_goal)
    cv::circle(img, px(spec.goal), std::max(3, static_cast<int>(spec.goal_tolerance * scale)), cv::Scalar(0, 140, 255), 2,
               cv::LINE_AA);
  if (spec.success == SuccessRule::kLeaveRegion)
    cv::rectangle(img, px(spec.region.min), px(spec.region.max), cv::Scalar(0, 140, 255), 2);
  cv::putText(img, spec.name + ": " + method + " (green success, red failure, x collision)", {10, 22},
              cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
  if (!cv::imwrite(path, img)) throw std::runtime_error("cannot write " + path);
}

FrameFigureWriter::FrameFigureWriter(const ExperimentSpec& spec, std::string folder)
    : spec_(spec), folder_(std::move(folder)) {
  std::filesystem::create_directories(folder_);
}

void FrameFigureWriter::operator()(const Observation& observation, const FrameReport& frame) {
  const bool still = written_ < spec_.frames.max_frames && frame.sequence % spec_.frames.every == 0;
  if (!still && !spec_.frames.video) return;
  const cv::Mat image = draw_frame_overlay(observation.rgb, spec_.robot.camera, spec_.robot, frame);
  if (still) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05llu.png", static_cast<unsigned long long>(frame.sequence));
    const std::string path = folder_ + "/" + name;
    if (!cv::imwrite(path, image)) throw std::runtime_error("cannot write " + path);
    ++written_;
  }
  if (spec_.frames.video) {
    if (!video_) {
      const std::string path = folder_ + ".avi";
      video_ = std::make_shared<cv::VideoWriter>(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), spec_.frame_rate,
                                                 image.size());
      if (!video_->isOpened()) throw std::runtime_error("cannot open the video " + path + " (MJPG)");
    }
    video_->write(image);
  }
}

}  // namespace saferpath::experiment
