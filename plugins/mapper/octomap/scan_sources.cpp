#include "scan_sources.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/calib3d.hpp>

namespace saferpath::octomap_memory {
namespace {

// A robot-frame point in the odometry frame of `pose` (z unchanged: planar odometry).
octomap::point3d to_odometry(const Pose2& pose, double x, double y, double z) {
  const Point2 q = pose.transform({x, y});
  return {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(z)};
}

}  // namespace

DepthScanner::DepthScanner(const CameraModel& camera, int stride, double band_min, double band_max, double max_range,
                           std::optional<double> planar_height)
    : camera_(camera),
      stride_(stride),
      band_min_(band_min),
      band_max_(band_max),
      max_range_(max_range),
      planar_height_(planar_height) {
  if (stride_ < 1) throw std::invalid_argument("octomap depth scanner: stride must be >= 1");
}

void DepthScanner::prepare(int width, int height) {
  if (width == rays_width_ && height == rays_height_) return;
  const CameraModel sized =
      (width == camera_.width() && height == camera_.height()) ? camera_ : camera_.resized(width, height);
  const CameraModel::Intrinsics& k = sized.intrinsics();
  std::vector<cv::Point2d> centres, normalised;
  rays_.clear();
  for (int v = stride_ / 2; v < height; v += stride_)
    for (int u = stride_ / 2; u < width; u += stride_) {
      centres.emplace_back(u, v);
      rays_.push_back({cv::Point(u, v), 0.0, 0.0, {}, 0});
    }
  const cv::Matx33d camera_matrix(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const std::vector<double> distortion(k.distortion.begin(), k.distortion.end());
  if (!centres.empty())
    cv::undistortPoints(centres, normalised, camera_matrix, distortion, cv::noArray(), cv::noArray(),
                        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  const auto eye = camera_.camera_to_robot(0.0, 0.0, 0.0);
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < rays_.size(); ++i) {
    Ray& r = rays_[i];
    r.xn = normalised[i].x;
    r.yn = normalised[i].y;
    const auto p = camera_.camera_to_robot(r.xn, r.yn, 1.0);
    r.d = {p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]};
    const double azimuth = std::atan2(r.d[1], r.d[0]);
    lo = std::min(lo, azimuth);
    hi = std::max(hi, azimuth);
  }
  bins_ = std::max(1, (width + stride_ - 1) / stride_);
  azimuth_min_ = lo;
  azimuth_step_ = std::max(1e-9, (hi - lo) / bins_);
  for (Ray& r : rays_)
    r.bin = std::clamp(static_cast<int>((std::atan2(r.d[1], r.d[0]) - lo) / azimuth_step_), 0, bins_ - 1);
  rays_width_ = width;
  rays_height_ = height;
}

Scan DepthScanner::scan(const cv::Mat& depth, const Pose2& pose) {
  if (depth.type() != CV_32FC1) throw std::invalid_argument("octomap: the depth image is not CV_32FC1 (metres)");
  prepare(depth.cols, depth.rows);
  return planar_height_ ? planar(depth, pose) : volumetric(depth, pose);
}

Scan DepthScanner::volumetric(const cv::Mat& depth, const Pose2& pose) const {
  Scan out;
  const auto eye = camera_.camera_to_robot(0.0, 0.0, 0.0);
  out.origin = to_odometry(pose, eye[0], eye[1], eye[2]);
  for (const Ray& r : rays_) {
    const double z = depth.at<float>(r.pixel.y, r.pixel.x);
    if (std::isinf(z) && z > 0) {  // nothing within the sensor's range: free, cut at max_range
      const double t = 2.0 * max_range_ / std::sqrt(r.xn * r.xn + r.yn * r.yn + 1.0);
      out.free_ends.push_back(to_odometry(pose, eye[0] + t * r.d[0], eye[1] + t * r.d[1], eye[2] + t * r.d[2]));
      continue;
    }
    if (!(z > 0.0) || !std::isfinite(z)) continue;  // NaN, 0, negative: no measurement
    const double px = eye[0] + z * r.d[0], py = eye[1] + z * r.d[1], pz = eye[2] + z * r.d[2];
    const octomap::point3d q = to_odometry(pose, px, py, pz);
    if (pz >= band_min_ && pz <= band_max_)
      out.hits.push_back(q);
    else
      out.free_ends.push_back(q);
  }
  return out;
}

Scan DepthScanner::planar(const cv::Mat& depth, const Pose2& pose) const {
  const auto eye = camera_.camera_to_robot(0.0, 0.0, 0.0);
  const double height = *planar_height_;
  struct Bin {
    double hit = INFINITY;  // nearest band hit, horizontal range
    double hit_x = 0.0, hit_y = 0.0;
    double free = 0.0;      // farthest horizontal range seen free within the band
  };
  std::vector<Bin> bins(static_cast<std::size_t>(bins_));
  for (const Ray& r : rays_) {
    const double z = depth.at<float>(r.pixel.y, r.pixel.x);
    const bool unbounded = std::isinf(z) && z > 0;
    if (!unbounded && (!(z > 0.0) || !std::isfinite(z))) continue;
    const double horizontal = std::hypot(r.d[0], r.d[1]);  // per unit depth
    if (!(horizontal > 1e-12)) continue;                    // looking straight down or up
    Bin& b = bins[static_cast<std::size_t>(r.bin)];
    const double t_end = unbounded ? INFINITY : z;
    if (!unbounded) {
      const double pz = eye[2] + z * r.d[2];
      if (pz >= band_min_ && pz <= band_max_) {
        const double range = z * horizontal;
        if (range < b.hit) b = {range, eye[0] + z * r.d[0], eye[1] + z * r.d[1], b.free};
        continue;
      }
    }
    // Free along the line of sight up to where it leaves the band (t: depth along the ray); a
    // line of sight that never enters the band says nothing about it.
    double t_exit = t_end;
    if (r.d[2] > 1e-12) {
      if (eye[2] > band_max_) continue;
      t_exit = std::min(t_exit, (band_max_ - eye[2]) / r.d[2]);
    } else if (r.d[2] < -1e-12) {
      if (eye[2] < band_min_) continue;
      t_exit = std::min(t_exit, (band_min_ - eye[2]) / r.d[2]);
    } else if (eye[2] < band_min_ || eye[2] > band_max_) {
      continue;
    }
    b.free = std::max(b.free, std::min(t_exit * horizontal, 2.0 * max_range_));
  }
  Scan out;
  out.origin = to_odometry(pose, eye[0], eye[1], height);
  for (int i = 0; i < bins_; ++i) {
    const Bin& b = bins[static_cast<std::size_t>(i)];
    if (std::isfinite(b.hit)) {
      out.hits.push_back(to_odometry(pose, b.hit_x, b.hit_y, height));
    } else if (b.free > 0.0) {
      const double azimuth = azimuth_min_ + (i + 0.5) * azimuth_step_;
      out.free_ends.push_back(
          to_odometry(pose, eye[0] + b.free * std::cos(azimuth), eye[1] + b.free * std::sin(azimuth), height));
    }
  }
  return out;
}

GroundBoundaryScanner::GroundBoundaryScanner(const CameraModel& camera, double scan_height, double max_range)
    : camera_(camera), scan_height_(scan_height), max_range_(max_range) {}

const CameraModel& GroundBoundaryScanner::camera_for(int width, int height) {
  if (!sized_ || sized_->width() != width || sized_->height() != height)
    sized_ = (camera_.width() == width && camera_.height() == height) ? camera_ : camera_.resized(width, height);
  return *sized_;
}

Scan GroundBoundaryScanner::scan(const cv::Mat& score_image, const Pose2& pose) {
  if (score_image.empty() || score_image.type() != CV_32FC1)
    throw std::invalid_argument(
        "octomap: source ground_projection needs a per-frame mapper whose field has a CV_32FC1 image in image space "
        "(tsm)");
  const CameraModel& camera = camera_for(score_image.cols, score_image.rows);
  const CameraModel::Mount& mount = camera.mount();
  const Point2 eye{mount.x_offset, mount.y_offset};
  Scan out;
  out.origin = to_odometry(pose, eye.x, eye.y, scan_height_);
  const int rows = score_image.rows;
  for (int u = 0; u < score_image.cols; ++u) {
    int boundary = -1;  // first non-free row from the bottom
    for (int v = rows - 1; v >= 0; --v)
      if (!(score_image.at<float>(v, u) < 0.0f)) {
        boundary = v;
        break;
      }
    // The floor point of the boundary pixel's lower edge, or of the column's top edge.
    const double edge_v = boundary >= 0 ? boundary + 0.5 : -0.5;
    const std::optional<Point2> end = camera.backproject({static_cast<double>(u), edge_v});
    if (end && norm(*end - eye) <= max_range_) {
      const octomap::point3d q = to_odometry(pose, end->x, end->y, scan_height_);
      (boundary >= 0 ? out.hits : out.free_ends).push_back(q);
      continue;
    }
    // Beyond the range or above the horizon: free along the column's floor direction, cut at max_range.
    const std::optional<Point2> near = camera.backproject({static_cast<double>(u), rows - 0.5});
    const std::optional<Point2> toward = end ? end : near;
    if (!toward) continue;  // the column sees no floor at all
    const Point2 d = *toward - eye;
    const double length = norm(d);
    if (!(length > 1e-9)) continue;
    const Point2 far = eye + (2.0 * max_range_ / length) * d;
    out.free_ends.push_back(to_odometry(pose, far.x, far.y, scan_height_));
  }
  return out;
}

}  // namespace saferpath::octomap_memory
