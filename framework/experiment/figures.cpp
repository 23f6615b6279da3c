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

namespace {

// A trial's end marker by outcome, drawn at `at`.
void draw_end(cv::Mat& img, cv::Point at, const std::string& outcome) {
  if (outcome == "success") {
    cv::circle(img, at, 5, cv::Scalar(40, 140, 40), -1, cv::LINE_AA);
  } else if (outcome == "collision") {
    cv::drawMarker(img, at, cv::Scalar(0, 0, 200), cv::MARKER_TILTED_CROSS, 12, 3);
  } else if (outcome == "stuck") {
    cv::rectangle(img, at - cv::Point(5, 5), at + cv::Point(5, 5), cv::Scalar(0, 130, 230), -1);
  } else {  // timeout
    cv::drawMarker(img, at, cv::Scalar(160, 40, 160), cv::MARKER_TRIANGLE_UP, 12, 2);
  }
}

// One panel: `record`'s trial over its own world, metres on its edges.
cv::Mat trial_panel(const ExperimentSpec& spec, const TrialRecord& record, const Bounds2& b, double scale) {
  const sim::World world = sim::World::from_parameters(spec.scene, trial_seed(spec.seed, record.trial));
  const double margin = 0.5;
  const int left = 34, bottom = 22;  // room for the tick labels
  const int W = left + std::max(32, static_cast<int>((b.max.x - b.min.x + 2 * margin) * scale));
  const int H = bottom + 18 + std::max(32, static_cast<int>((b.max.y - b.min.y + 2 * margin) * scale));
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto px = [&](Point2 p) {
    return cv::Point(left + static_cast<int>((p.x - b.min.x + margin) * scale),
                     18 + static_cast<int>((b.max.y + margin - p.y) * scale));
  };
  // Obstacles: the world's exact clearance at each pixel centre (no shape code here).
  for (int v = 18; v < H - bottom; ++v)
    for (int u = left; u < W; ++u) {
      const Point2 p{b.min.x - margin + (u - left + 0.5) / scale, b.max.y + margin - (v - 18 + 0.5) / scale};
      cv::Vec3b& c = img.at<cv::Vec3b>(v, u);
      if (world.clearance(p, sim::LayerSet::only(sim::Layer::kPrior)) <= 0) c = {70, 70, 70};
      else if (world.clearance(p, sim::LayerSet::only(sim::Layer::kUnseen)) <= 0) c = {150, 150, 200};
      else c = {245, 245, 245};
    }
  // Metre ticks: every 1, 2 or 5 m, whichever keeps them about 60 px apart.
  const double step = 60.0 / scale <= 1.0 ? 1.0 : (60.0 / scale <= 2.0 ? 2.0 : 5.0);
  for (double x = std::ceil((b.min.x - margin) / step) * step; x <= b.max.x + margin; x += step) {
    const cv::Point at = px({x, b.min.y - margin});
    cv::line(img, at, at + cv::Point(0, 4), cv::Scalar(0, 0, 0), 1);
    cv::putText(img, std::to_string(static_cast<int>(std::lround(x))), at + cv::Point(-6, 16), cv::FONT_HERSHEY_SIMPLEX,
                0.35, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  for (double y = std::ceil((b.min.y - margin) / step) * step; y <= b.max.y + margin; y += step) {
    const cv::Point at = px({b.min.x - margin, y});
    cv::line(img, at, at - cv::Point(4, 0), cv::Scalar(0, 0, 0), 1);
    cv::putText(img, std::to_string(static_cast<int>(std::lround(y))), at + cv::Point(-28, 4), cv::FONT_HERSHEY_SIMPLEX,
                0.35, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  const cv::Scalar colour = record.success ? cv::Scalar(60, 160, 60) : cv::Scalar(50, 50, 210);  // BGR
  for (std::size_t i = 1; i < record.path.size(); ++i)
    cv::line(img, px(record.path[i - 1]), px(record.path[i]), colour, 2, cv::LINE_AA);
  for (const Point2& c : record.collision_points)
    cv::drawMarker(img, px(c), cv::Scalar(0, 0, 0), cv::MARKER_TILTED_CROSS, 10, 2);
  cv::circle(img, px(spec.start.position()), 5, cv::Scalar(200, 120, 0), -1, cv::LINE_AA);
  if (spec.has_goal)
    cv::circle(img, px(spec.goal), std::max(3, static_cast<int>(spec.goal_tolerance * scale)), cv::Scalar(0, 140, 255), 2,
               cv::LINE_AA);
  if (spec.success == SuccessRule::kLeaveRegion)
    cv::rectangle(img, px(spec.region.min), px(spec.region.max), cv::Scalar(0, 140, 255), 2);
  draw_end(img, px(record.final_pose.position()), record.outcome);
  cv::putText(img, "trial " + std::to_string(record.trial) + ": " + record.outcome, {left, 13}, cv::FONT_HERSHEY_SIMPLEX,
              0.4, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
  return img;
}

}  // namespace

void write_paths_figure(const ExperimentSpec& spec, const std::string& method, const std::vector<TrialRecord>& records,
                        const std::string& path) {
  std::vector<const TrialRecord*> trials;
  for (const TrialRecord& r : records)
    if (r.method == method && static_cast<int>(trials.size()) < kPathsFigurePanels) trials.push_back(&r);
  std::sort(trials.begin(), trials.end(), [](const TrialRecord* a, const TrialRecord* b) { return a->trial < b->trial; });
  // One extent for every panel: the scene, the mission and every path shown.
  Bounds2 b = sim::World::from_parameters(spec.scene, trial_seed(spec.seed, 0)).bounds();
  b = b.united({spec.start.position(), spec.start.position()});
  if (spec.has_goal) b = b.united({spec.goal, spec.goal});
  for (const TrialRecord* r : trials)
    for (const Point2& p : r->path) b = b.united({p, p});
  const double w_m = b.max.x - b.min.x + 1.0, h_m = b.max.y - b.min.y + 1.0;
  const int columns = trials.size() <= 1 ? 1 : (w_m > 2 * h_m ? 2 : 4);
  const double scale = std::clamp(std::min((1600.0 / columns - 40) / w_m, 500.0 / h_m), 8.0, 200.0);  // px per metre
  std::vector<cv::Mat> panels;
  for (const TrialRecord* r : trials) panels.push_back(trial_panel(spec, *r, b, scale));
  const int header = 30;
  const int pw = panels.empty() ? 400 : panels[0].cols, ph = panels.empty() ? 100 : panels[0].rows;
  const int rows = static_cast<int>((panels.size() + columns - 1) / columns);
  cv::Mat img(header + std::max(1, rows) * ph, columns * pw, CV_8UC3, cv::Scalar(255, 255, 255));
  for (std::size_t i = 0; i < panels.size(); ++i)
    panels[i].copyTo(img(cv::Rect(static_cast<int>(i % columns) * pw, header + static_cast<int>(i / columns) * ph, pw, ph)));
  cv::putText(img,
              spec.name + ": " + method + " - each trial over its own world (m); end: disc success, x collision, "
                                          "square stuck, triangle timeout",
              {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
  if (!cv::imwrite(path, img)) throw std::runtime_error("cannot write " + path);
}

FrameFigureWriter::FrameFigureWriter(const ExperimentSpec& spec, std::string folder)
    : spec_(spec), folder_(std::move(folder)) {
  std::filesystem::create_directories(folder_);
}

void FrameFigureWriter::operator()(const Observation& observation, const FrameReport& frame) {
  const bool still = written_ < spec_.frames.max_frames && frame.sequence % spec_.frames.every == 0;
  if (still) {
    write(observation, frame);
    ++written_;
    tail_.clear();
  } else {
    tail_.emplace_back(observation, frame);  // the images are this frame's own buffers (run_trial renders anew)
    if (tail_.size() > kTailFrames) tail_.erase(tail_.begin());
  }
  if (spec_.frames.video) {
    const cv::Mat image = draw_frame_overlay(observation.rgb, spec_.robot.camera, spec_.robot, frame);
    if (!video_) {
      const std::string path = folder_ + ".avi";
      video_ = std::make_shared<cv::VideoWriter>(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), spec_.frame_rate,
                                                 image.size());
      if (!video_->isOpened()) throw std::runtime_error("cannot open the video " + path + " (MJPG)");
    }
    video_->write(image);
  }
}

FrameObserver FrameFigureWriter::observer() {
  return [this](const Observation& observation, const FrameReport& frame) { (*this)(observation, frame); };
}

void FrameFigureWriter::finish() {
  for (const auto& [observation, frame] : tail_) write(observation, frame);
  tail_.clear();
}

void FrameFigureWriter::write(const Observation& observation, const FrameReport& frame) {
  const cv::Mat image = draw_frame_overlay(observation.rgb, spec_.robot.camera, spec_.robot, frame);
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05llu.png", static_cast<unsigned long long>(frame.sequence));
  const std::string path = folder_ + "/" + name;
  if (!cv::imwrite(path, image)) throw std::runtime_error("cannot write " + path);
}

}  // namespace saferpath::experiment
