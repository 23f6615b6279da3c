#include "saferpath/frame_overlay.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace saferpath {
namespace {

const cv::Scalar kGuidance(0, 220, 255);   // BGR yellow
const cv::Scalar kSample(170, 170, 170);   // grey
const cv::Scalar kFeasible(80, 220, 60);   // green
const cv::Scalar kInfeasible(60, 60, 230); // red
const cv::Scalar kText(240, 240, 240);

// The camera panel: ground points projected through the camera, in enlarged pixels.
struct CameraPanel {
  const CameraModel& camera;
  double scale;
  bool project(Point2 ground, cv::Point2d& out) const {
    const auto p = camera.project_ground(ground);
    if (!p) return false;
    out = {(p->u + 0.5) * scale - 0.5, (p->v + 0.5) * scale - 0.5};
    return true;
  }
};

// The top-down panel: robot frame, x up, y to the left, `ppm` pixels per metre.
struct TopPanel {
  int size;
  double ahead, behind;
  double ppm() const { return size / (ahead + behind); }
  cv::Point2d pixel(Point2 p) const { return {size * 0.5 - p.y * ppm(), (ahead - p.x) * ppm()}; }
  Point2 ground(double u, double v) const { return {ahead - (v + 0.5) / ppm(), (size * 0.5 - (u + 0.5)) / ppm()}; }
};

// Draws the part of a trajectory that `to_pixel` can place, as one polyline per visible run.
template <typename ToPixel>
void draw_path(cv::Mat& img, const Trajectory& t, const ToPixel& to_pixel, const cv::Scalar& colour, int thickness,
               bool dots) {
  const int shift = 4;  // sub-pixel precision for anti-aliased lines
  const double f = 1 << shift;
  std::vector<cv::Point> run;
  const auto flush = [&] {
    if (run.size() >= 2) cv::polylines(img, run, false, colour, thickness, cv::LINE_AA, shift);
    run.clear();
  };
  for (const Pose2& p : t.poses) {
    cv::Point2d q;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !to_pixel(p.position(), q)) {
      flush();
      continue;
    }
    const cv::Point fixed(static_cast<int>(std::lround(q.x * f)), static_cast<int>(std::lround(q.y * f)));
    run.push_back(fixed);
    if (dots) cv::circle(img, fixed, thickness + 1, colour, cv::FILLED, cv::LINE_AA, shift);
  }
  flush();
}

void draw_trajectories(cv::Mat& img, const FrameReport& frame, const OverlayStyle& style, int thickness,
                       const std::function<bool(Point2, cv::Point2d&)>& to_pixel) {
  if (style.draw_samples)
    for (const Trajectory& s : frame.guidance.samples) draw_path(img, s, to_pixel, kSample, 1, false);
  if (frame.guidance.status == Guidance::Status::kOk)
    draw_path(img, frame.guidance.trajectory, to_pixel, kGuidance, thickness, true);
  if (!frame.refinement.trajectory.poses.empty())
    draw_path(img, frame.refinement.trajectory, to_pixel, frame.refinement.feasible ? kFeasible : kInfeasible,
              thickness, true);
}

cv::Mat camera_panel(const cv::Mat& rgb, const CameraModel& camera, const FrameReport& frame,
                     const OverlayStyle& style) {
  const int s = std::max(1, style.camera_scale);
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::Mat panel;
  cv::resize(bgr, panel, cv::Size(rgb.cols * s, rgb.rows * s), 0, 0, cv::INTER_NEAREST);
  const cv::Mat map = frame.field ? frame.field->image() : cv::Mat();
  if (!map.empty() && map.type() == CV_32FC1) {
    cv::Mat colours(map.size(), CV_8UC3);
    for (int v = 0; v < map.rows; ++v)
      for (int u = 0; u < map.cols; ++u) colours.at<cv::Vec3b>(v, u) = score_colour(map.at<float>(v, u));
    cv::Mat big;
    cv::resize(colours, big, panel.size(), 0, 0, cv::INTER_NEAREST);
    const double a = std::clamp(style.score_opacity, 0.0, 1.0);
    cv::addWeighted(panel, 1.0 - a, big, a, 0.0, panel);
  }
  const CameraPanel cp{camera, static_cast<double>(s)};
  draw_trajectories(panel, frame, style, std::max(1, s / 2),
                    [&](Point2 g, cv::Point2d& out) { return cp.project(g, out); });
  return panel;
}

cv::Mat top_panel(const CameraModel& camera, const RobotDescription& robot, const FrameReport& frame,
                  const OverlayStyle& style, int size) {
  const TopPanel tp{size, std::max(0.5, style.top_view_ahead), std::max(0.0, style.top_view_behind)};
  cv::Mat panel(size, size, CV_8UC3, cv::Scalar(40, 40, 40));
  if (frame.field) {
    // The field at every panel pixel, in one batched query.
    std::vector<Point2> points;
    points.reserve(static_cast<std::size_t>(size) * size);
    for (int v = 0; v < size; ++v)
      for (int u = 0; u < size; ++u) points.push_back(tp.ground(u, v));
    std::vector<double> scores(points.size());
    frame.field->score(points.data(), points.size(), scores.data());
    for (int v = 0; v < size; ++v)
      for (int u = 0; u < size; ++u) panel.at<cv::Vec3b>(v, u) = score_colour(scores[static_cast<std::size_t>(v) * size + u]);
  }
  // The camera's horizontal field of view on the floor (its image's left and right edges).
  const double half_fov = std::atan2(0.5 * camera.width(), camera.intrinsics().fx);
  const Point2 c{camera.mount().x_offset, camera.mount().y_offset};
  const double reach = tp.ahead + tp.behind;
  for (double side : {-1.0, 1.0}) {
    const Point2 end{c.x + reach * std::cos(half_fov), c.y + side * reach * std::sin(half_fov)};
    cv::line(panel, tp.pixel(c), tp.pixel(end), cv::Scalar(200, 200, 200), 1, cv::LINE_AA);
  }
  // The footprint.
  if (robot.footprint.shape == Footprint::Shape::kCircle) {
    cv::circle(panel, tp.pixel({0, 0}), std::max(1, static_cast<int>(robot.footprint.radius * tp.ppm())),
               cv::Scalar(255, 200, 120), 1, cv::LINE_AA);
  } else {
    const double hl = 0.5 * robot.footprint.length, hw = 0.5 * robot.footprint.width;
    cv::rectangle(panel, tp.pixel({hl, hw}), tp.pixel({-hl, -hw}), cv::Scalar(255, 200, 120), 1, cv::LINE_AA);
  }
  draw_trajectories(panel, frame, style, 2, [&](Point2 g, cv::Point2d& out) {
    out = tp.pixel(g);
    return true;
  });
  return panel;
}

std::string caption(const FrameReport& frame) {
  std::ostringstream out;
  out << "frame " << frame.sequence << ": " << to_string(frame.decision.action);
  if (!frame.decision.reason.empty()) out << " (" << frame.decision.reason << ")";
  return out.str();
}

std::string refinement_line(const FrameReport& frame) {
  if (frame.stage_failed) return "stage failed: " + frame.failure;
  std::ostringstream out;
  out << "guidance " << to_string(frame.guidance.status) << "; refinement "
      << (frame.refinement.status.empty() ? "-" : frame.refinement.status);
  if (!frame.refinement.parameters.empty()) {
    out << " params [";
    for (std::size_t i = 0; i < frame.refinement.parameters.size(); ++i)
      out << (i ? ", " : "") << std::round(frame.refinement.parameters[i] * 100.0) / 100.0;
    out << "]";
  }
  return out.str();
}

}  // namespace

cv::Vec3b score_colour(double score) {
  if (!std::isfinite(score)) return {255, 0, 255};
  const double s = std::clamp(score, -1.0, 1.0);
  const auto c = [](double v) { return static_cast<unsigned char>(std::clamp(v, 0.0, 255.0)); };
  if (s <= 0.0) return {c(40 + 60 * -s), c(60 + 180 * -s), c(40)};  // free: dark to bright green
  return {c(40), c(60 * (1.0 - s)), c(90 + 165 * s)};              // obstacle: dark to bright red
}

cv::Mat draw_frame_overlay(const cv::Mat& rgb, const CameraModel& camera, const RobotDescription& robot,
                           const FrameReport& frame, const OverlayStyle& style) {
  if (rgb.type() != CV_8UC3 || rgb.cols != camera.width() || rgb.rows != camera.height())
    throw std::invalid_argument("draw_frame_overlay: the image must be CV_8UC3 of the camera's size (" +
                                std::to_string(camera.width()) + "x" + std::to_string(camera.height()) + ")");
  const cv::Mat left = camera_panel(rgb, camera, frame, style);
  const int side = style.top_view_size > 0 ? style.top_view_size : left.rows;
  const cv::Mat right = top_panel(camera, robot, frame, style, side);
  const int caption_height = style.draw_text ? 44 : 0;
  const int height = std::max(left.rows, right.rows) + caption_height;
  cv::Mat out(height, left.cols + right.cols, CV_8UC3, cv::Scalar(25, 25, 25));
  left.copyTo(out(cv::Rect(0, 0, left.cols, left.rows)));
  right.copyTo(out(cv::Rect(left.cols, 0, right.cols, right.rows)));
  if (style.draw_text) {
    const int y = std::max(left.rows, right.rows);
    cv::putText(out, caption(frame), {6, y + 17}, cv::FONT_HERSHEY_SIMPLEX, 0.42, kText, 1, cv::LINE_AA);
    cv::putText(out, refinement_line(frame), {6, y + 37}, cv::FONT_HERSHEY_SIMPLEX, 0.42, kText, 1, cv::LINE_AA);
  }
  return out;
}

}  // namespace saferpath
