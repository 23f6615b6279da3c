#include "saferpath/camera_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>

namespace saferpath {
namespace {

constexpr double kMinDepth = 1e-6;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("camera model: " + what);
}

LensCoefficients lens_of(const CameraModel::Intrinsics& k) {
  const auto& d = k.distortion;  // OpenCV's order: k1 k2 p1 p2 k3
  LensCoefficients lens;
  lens.fx = k.fx;
  lens.fy = k.fy;
  lens.cx = k.cx;
  lens.cy = k.cy;
  lens.k1 = d[0];
  lens.k2 = d[1];
  lens.p1 = d[2];
  lens.p2 = d[3];
  lens.k3 = d[4];
  return lens;
}

}  // namespace

CameraModel::CameraModel(const Intrinsics& intrinsics, const Mount& mount)
    : intrinsics_(intrinsics), lens_(lens_of(intrinsics)), mount_(mount) {
  const Intrinsics& k = intrinsics_;
  require(std::isfinite(k.fx) && k.fx > 0 && std::isfinite(k.fy) && k.fy > 0,
          "focal lengths must be finite and > 0");
  require(std::isfinite(k.cx) && std::isfinite(k.cy), "principal point must be finite");
  require(k.width > 0 && k.height > 0, "image size must be > 0");
  for (double d : k.distortion) require(std::isfinite(d), "distortion must be finite");
  require(std::isfinite(mount.height) && mount.height > 0, "mount height must be > 0");
  require(std::isfinite(mount.x_offset) && std::isfinite(mount.y_offset), "offsets must be finite");
  require(std::isfinite(mount.pitch) && std::abs(mount.pitch) < M_PI / 2, "|pitch| must be < pi/2");

  const double c = std::cos(mount.pitch), s = std::sin(mount.pitch);
  // Camera axes in robot coordinates: X right = -y, Y down, Z optical axis tilted down by pitch.
  rotation_ = {0.0, -1.0, 0.0,   //
               -s, 0.0, -c,      //
               c, 0.0, -s};

  // Field of view of the undistorted image: the largest normalised radius of the corners.
  const double w = k.width, h = k.height;
  std::vector<cv::Point2d> corners{{-0.5, -0.5}, {w - 0.5, -0.5}, {-0.5, h - 0.5},
                                   {w - 0.5, h - 0.5}, {k.cx, -0.5}, {k.cx, h - 0.5},
                                   {-0.5, k.cy}, {w - 0.5, k.cy}};
  std::vector<cv::Point2d> normalised;
  const cv::Matx33d camera_matrix(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const std::vector<double> dist(k.distortion.begin(), k.distortion.end());
  cv::undistortPoints(corners, normalised, camera_matrix, dist);
  for (const cv::Point2d& p : normalised)
    max_normalized_radius2_ = std::max(max_normalized_radius2_, p.x * p.x + p.y * p.y);
  max_normalized_radius2_ *= 1.1025;  // 5 % margin in radius
}

std::array<double, 3> CameraModel::robot_to_camera(double x, double y, double z) const {
  const double dx = x - mount_.x_offset, dy = y - mount_.y_offset, dz = z - mount_.height;
  const auto& r = rotation_;
  return {r[0] * dx + r[1] * dy + r[2] * dz, r[3] * dx + r[4] * dy + r[5] * dz,
          r[6] * dx + r[7] * dy + r[8] * dz};
}

std::array<double, 3> CameraModel::camera_to_robot(double X, double Y, double Z) const {
  const auto& r = rotation_;  // rows: the camera axes in robot coordinates, so robot = R^T cam + t
  return {r[0] * X + r[3] * Y + r[6] * Z + mount_.x_offset, r[1] * X + r[4] * Y + r[7] * Z + mount_.y_offset,
          r[2] * X + r[5] * Y + r[8] * Z + mount_.height};
}

std::optional<Pixel> CameraModel::project(double x, double y, double z) const {
  const auto [X, Y, Z] = robot_to_camera(x, y, z);
  if (!(Z > kMinDepth)) return std::nullopt;
  const LensPoint<ScalarArithmetic> p = through_lens(LensTerms<ScalarArithmetic>(lens_), X / Z, Y / Z);
  return Pixel{p.u, p.v};
}

std::optional<Point2> CameraModel::backproject(Pixel pixel) const {
  const Intrinsics& k = intrinsics_;
  const cv::Matx33d camera_matrix(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const std::vector<double> dist(k.distortion.begin(), k.distortion.end());
  std::vector<cv::Point2d> in{{pixel.u, pixel.v}}, out;
  // Enough iterations for the strong distortion of wide lenses to converge to ~1e-12.
  cv::undistortPoints(in, out, camera_matrix, dist, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-14));
  const double xn = out[0].x, yn = out[0].y;
  // Ray direction in robot coordinates: xn * X_axis + yn * Y_axis + Z_axis.
  const auto& r = rotation_;
  const double dx = xn * r[0] + yn * r[3] + r[6];
  const double dy = xn * r[1] + yn * r[4] + r[7];
  const double dz = xn * r[2] + yn * r[5] + r[8];
  if (!(dz < -1e-12)) return std::nullopt;  // parallel to or rising above the ground
  const double t = mount_.height / -dz;
  return Point2{mount_.x_offset + t * dx, mount_.y_offset + t * dy};
}

double CameraModel::nearest_visible_floor() const {
  double nearest = 0.0;
  for (int u = 0; u < width(); ++u)
    if (const auto g = backproject({static_cast<double>(u), height() - 1.0})) nearest = std::max(nearest, g->x);
  return nearest;
}

bool CameraModel::is_visible(Point2 ground) const {
  const auto [X, Y, Z] = robot_to_camera(ground.x, ground.y, 0.0);
  if (!(Z > kMinDepth)) return false;
  const double xn = X / Z, yn = Y / Z;
  if (xn * xn + yn * yn > max_normalized_radius2_) return false;
  const std::optional<Pixel> p = project_ground(ground);
  return p && p->u >= -0.5 && p->u < intrinsics_.width - 0.5 && p->v >= -0.5 &&
         p->v < intrinsics_.height - 0.5;
}

GroundProjection CameraModel::project_ground_with_jacobian(Point2 ground) const {
  GroundProjection out;
  const auto [X, Y, Z] = robot_to_camera(ground.x, ground.y, 0.0);
  if (!(Z > kMinDepth)) return out;  // also rejects NaN
  out.in_front = true;
  const auto& r = rotation_;
  // d(X, Y, Z)/dx is the first column of the rotation, d/dy the second.
  const double inv_z = 1.0 / Z;
  const double xn = X * inv_z, yn = Y * inv_z;
  const double dxn_dx = (r[0] - xn * r[6]) * inv_z, dxn_dy = (r[1] - xn * r[7]) * inv_z;
  const double dyn_dx = (r[3] - yn * r[6]) * inv_z, dyn_dy = (r[4] - yn * r[7]) * inv_z;

  const LensPoint<ScalarArithmetic> lens = through_lens(LensTerms<ScalarArithmetic>(lens_), xn, yn);
  const double k1 = lens_.k1, k2 = lens_.k2, p1 = lens_.p1, p2 = lens_.p2, k3 = lens_.k3;
  const double r2 = lens.r2, radial = lens.radial;
  out.in_field_of_view = r2 <= max_normalized_radius2_;
  const double dradial = k1 + r2 * (2.0 * k2 + 3.0 * r2 * k3);  // d radial / d r2
  // Distortion Jacobian d(xd, yd)/d(xn, yn); it is symmetric off the diagonal.
  const double dxd_dxn = radial + 2.0 * xn * xn * dradial + 2.0 * p1 * yn + 6.0 * p2 * xn;
  const double cross = 2.0 * xn * yn * dradial + 2.0 * p1 * xn + 2.0 * p2 * yn;
  const double dyd_dyn = radial + 2.0 * yn * yn * dradial + 6.0 * p1 * yn + 2.0 * p2 * xn;

  const Intrinsics& k = intrinsics_;
  out.pixel = {lens.u, lens.v};
  out.du_dx = k.fx * (dxd_dxn * dxn_dx + cross * dyn_dx);
  out.du_dy = k.fx * (dxd_dxn * dxn_dy + cross * dyn_dy);
  out.dv_dx = k.fy * (cross * dxn_dx + dyd_dyn * dyn_dx);
  out.dv_dy = k.fy * (cross * dxn_dy + dyd_dyn * dyn_dy);
  out.in_image = out.pixel.u >= -0.5 && out.pixel.u < k.width - 0.5 && out.pixel.v >= -0.5 &&
                 out.pixel.v < k.height - 0.5;
  return out;
}

namespace {

GroundProjectionCoefficients ground_projection_of(const CameraModel& camera) {
  GroundProjectionCoefficients c;
  const auto o = camera.robot_to_camera(0.0, 0.0, 0.0);
  const auto ex = camera.robot_to_camera(1.0, 0.0, 0.0);
  const auto ey = camera.robot_to_camera(0.0, 1.0, 0.0);
  for (int i = 0; i < 3; ++i) {
    c.a[3 * i + 0] = ex[i] - o[i];
    c.a[3 * i + 1] = ey[i] - o[i];
    c.a[3 * i + 2] = o[i];
  }
  c.lens = camera.lens();
  c.fov_r2 = camera.field_of_view_radius2();
  return c;
}

}  // namespace

GroundProjector::GroundProjector(const CameraModel& camera)
    : c_(ground_projection_of(camera)), lens_(c_.lens) {}

CameraModel CameraModel::resized(int width, int height) const {
  Intrinsics k = intrinsics_;
  const double sx = static_cast<double>(width) / k.width;
  const double sy = static_cast<double>(height) / k.height;
  k.fx *= sx;
  k.fy *= sy;
  // Pixel centres at integers: the image edge is at -0.5, so scale about it.
  k.cx = (k.cx + 0.5) * sx - 0.5;
  k.cy = (k.cy + 0.5) * sy - 0.5;
  k.width = width;
  k.height = height;
  return CameraModel(k, mount_);
}

}  // namespace saferpath
