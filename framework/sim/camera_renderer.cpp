#include "saferpath/sim/camera_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <opencv2/calib3d.hpp>

namespace saferpath::sim {
namespace {

std::uint8_t shade(std::uint8_t channel, double factor) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(channel * factor), 0L, 255L));
}

}  // namespace

CameraRenderer::CameraRenderer(const CameraModel& camera, RenderOptions options) : camera_(camera), options_(options) {
  if (!(options_.ambient >= 0.0 && options_.diffuse >= 0.0 && std::isfinite(options_.ambient) &&
        std::isfinite(options_.diffuse)))
    throw std::invalid_argument("camera renderer: ambient and diffuse must be finite and >= 0");
  if (!(options_.max_range > 0.0)) throw std::invalid_argument("camera renderer: max_range must be > 0");
  const Vec3& l = options_.light_direction;
  const double len = std::sqrt(l.x * l.x + l.y * l.y + l.z * l.z);
  if (!(len > 0.0) || !std::isfinite(len))
    throw std::invalid_argument("camera renderer: light direction must be non-zero");
  light_ = {l.x / len, l.y / len, l.z / len};

  // The camera's axes in robot coordinates, taken from the CameraModel itself: column j of its
  // rotation is robot_to_camera(mount + e_j) - robot_to_camera(mount).
  const CameraModel::Mount& m = camera_.mount();
  const auto base = camera_.robot_to_camera(m.x_offset, m.y_offset, m.height);
  std::array<std::array<double, 3>, 3> column{};  // column[j][i] = R(i, j)
  for (int j = 0; j < 3; ++j) {
    const auto moved = camera_.robot_to_camera(m.x_offset + (j == 0), m.y_offset + (j == 1), m.height + (j == 2));
    for (int i = 0; i < 3; ++i) column[j][i] = moved[i] - base[i];
  }

  // Undistort every pixel centre once, exactly as CameraModel::backproject does.
  const CameraModel::Intrinsics& k = camera_.intrinsics();
  std::vector<cv::Point2d> pixels;
  pixels.reserve(static_cast<std::size_t>(k.width) * k.height);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) pixels.emplace_back(u, v);
  std::vector<cv::Point2d> normalised;
  const cv::Matx33d camera_matrix(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const std::vector<double> dist(k.distortion.begin(), k.distortion.end());
  cv::undistortPoints(pixels, normalised, camera_matrix, dist, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-14));
  rays_.resize(normalised.size());
  for (std::size_t i = 0; i < normalised.size(); ++i) {
    const double c[3] = {normalised[i].x, normalised[i].y, 1.0};  // camera frame, unit depth
    Vec3& r = rays_[i];
    r.x = column[0][0] * c[0] + column[0][1] * c[1] + column[0][2] * c[2];
    r.y = column[1][0] * c[0] + column[1][1] * c[1] + column[1][2] * c[2];
    r.z = column[2][0] * c[0] + column[2][1] * c[1] + column[2][2] * c[2];
  }
}

Vec3 CameraRenderer::pixel_ray(int u, int v) const {
  if (u < 0 || v < 0 || u >= camera_.width() || v >= camera_.height())
    throw std::out_of_range("camera renderer: pixel outside the image");
  return rays_[static_cast<std::size_t>(v) * camera_.width() + u];
}

void CameraRenderer::render(const World& world, const Pose2& odom_pose, RenderedFrame& frame) const {
  const int w = camera_.width(), h = camera_.height();
  if (frame.rgb.rows != h || frame.rgb.cols != w || frame.rgb.type() != CV_8UC3 || !frame.rgb.isContinuous())
    frame.rgb.create(h, w, CV_8UC3);
  if (frame.depth.rows != h || frame.depth.cols != w || frame.depth.type() != CV_32FC1 || !frame.depth.isContinuous())
    frame.depth.create(h, w, CV_32FC1);

  const CameraModel::Mount& m = camera_.mount();
  const Point2 centre = odom_pose.transform({m.x_offset, m.y_offset});
  const Vec3 origin{centre.x, centre.y, m.height};
  const double c = std::cos(odom_pose.theta), s = std::sin(odom_pose.theta);
  const Floor& floor = world.floor();
  const Colour sky = world.sky();
  const std::vector<Obstacle>& obstacles = world.obstacles();
  const double floor_shade = options_.ambient + options_.diffuse * std::max(0.0, light_.z);
  const double inv_checker = 1.0 / floor.checker_size;
  constexpr float kSky = std::numeric_limits<float>::infinity();

  std::uint8_t* rgb = frame.rgb.ptr<std::uint8_t>();
  float* depth = frame.depth.ptr<float>();
  for (std::size_t i = 0; i < rays_.size(); ++i, rgb += 3) {
    const Vec3& r = rays_[i];
    const Vec3 d{c * r.x - s * r.y, s * r.x + c * r.y, r.z};
    const std::optional<RayHit> hit = world.cast_ray(origin, d, options_.max_range, options_.layers);
    if (!hit) {
      depth[i] = kSky;
      rgb[0] = sky.r, rgb[1] = sky.g, rgb[2] = sky.b;
      continue;
    }
    depth[i] = static_cast<float>(hit->t);
    Colour base;
    double factor = floor_shade;
    if (hit->obstacle == RayHit::kFloor) {
      const double px = origin.x + hit->t * d.x, py = origin.y + hit->t * d.y;
      const long parity =
          static_cast<long>(std::floor(px * inv_checker)) + static_cast<long>(std::floor(py * inv_checker));
      base = (parity & 1L) != 0 ? floor.checker_colour : floor.colour;
    } else {
      base = obstacles[static_cast<std::size_t>(hit->obstacle)].colour;
      const Vec3& n = hit->normal;
      factor = options_.ambient + options_.diffuse * std::max(0.0, n.x * light_.x + n.y * light_.y + n.z * light_.z);
    }
    rgb[0] = shade(base.r, factor), rgb[1] = shade(base.g, factor), rgb[2] = shade(base.b, factor);
  }
}

RenderedFrame CameraRenderer::render(const World& world, const Pose2& odom_pose) const {
  RenderedFrame frame;
  render(world, odom_pose, frame);
  return frame;
}

}  // namespace saferpath::sim
