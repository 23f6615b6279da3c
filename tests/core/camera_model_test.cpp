#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <opencv2/calib3d.hpp>

#include "saferpath/camera_model.h"

namespace saferpath {
namespace {

CameraModel go2_like_camera() {
  CameraModel::Intrinsics k;
  k.fx = 58.3434;
  k.fy = 58.3434;
  k.cx = 48.4914;
  k.cy = 47.4069;
  k.distortion = {-0.043, 0.042, 0.0007, -0.0016, 0.001};
  k.width = 96;
  k.height = 96;
  CameraModel::Mount m;
  m.height = 0.40;
  m.x_offset = 0.08;
  m.y_offset = -0.02;
  m.pitch = 0.1745;
  return CameraModel(k, m);
}

// The camera pose built independently of CameraModel: rotation from robot to optical axes
// (optical Z forward tilted down by pitch, X = robot -y, Y = Z x X) and the optical centre.
void reference_extrinsics(const CameraModel& cam, cv::Mat& rvec, cv::Mat& tvec) {
  const double p = cam.mount().pitch;
  const cv::Vec3d z(std::cos(p), 0.0, -std::sin(p));
  const cv::Vec3d x(0.0, -1.0, 0.0);
  const cv::Vec3d y = z.cross(x);
  const cv::Matx33d r(x[0], x[1], x[2], y[0], y[1], y[2], z[0], z[1], z[2]);
  const cv::Vec3d c(cam.mount().x_offset, cam.mount().y_offset, cam.mount().height);
  const cv::Vec3d t = -(r * c);
  cv::Rodrigues(cv::Mat(r), rvec);
  tvec = (cv::Mat_<double>(3, 1) << t[0], t[1], t[2]);
}

TEST(CameraModel, ProjectMatchesOpenCvProjectPointsWithDistortionAndPitch) {
  const CameraModel cam = go2_like_camera();
  cv::Mat rvec, tvec;
  reference_extrinsics(cam, rvec, tvec);
  const auto& k = cam.intrinsics();
  const cv::Matx33d camera_matrix(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const std::vector<double> dist(k.distortion.begin(), k.distortion.end());

  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> fwd(0.5, 6.0), lat(-2.0, 2.0), up(0.0, 1.0);
  std::vector<cv::Point3d> points;
  for (int i = 0; i < 500; ++i) points.emplace_back(fwd(rng), lat(rng), up(rng));
  std::vector<cv::Point2d> expected;
  cv::projectPoints(points, rvec, tvec, camera_matrix, dist, expected);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto px = cam.project(points[i].x, points[i].y, points[i].z);
    ASSERT_TRUE(px.has_value());
    EXPECT_NEAR(px->u, expected[i].x, 1e-9) << i;
    EXPECT_NEAR(px->v, expected[i].y, 1e-9) << i;
  }
}

TEST(CameraModel, BackprojectInvertsProjectOnTheGround) {
  const CameraModel cam = go2_like_camera();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> fwd(0.8, 5.0), lat(-1.0, 1.0);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const Point2 g{fwd(rng), lat(rng)};
    const auto px = cam.project_ground(g);
    ASSERT_TRUE(px);
    const auto back = cam.backproject(*px);
    ASSERT_TRUE(back);
    EXPECT_NEAR(back->x, g.x, 1e-6);
    EXPECT_NEAR(back->y, g.y, 1e-6);
    ++checked;
  }
  EXPECT_EQ(checked, 300);
}

TEST(CameraModel, PixelsAboveTheHorizonHaveNoGroundPoint) {
  const CameraModel cam = go2_like_camera();
  EXPECT_FALSE(cam.backproject({48.0, 0.0}).has_value());  // pitched 10 deg down: top row is above the horizon
  EXPECT_TRUE(cam.backproject({48.0, 95.0}).has_value());
}

TEST(CameraModel, OfficialTurtlebotGeometry) {
  // docs/official-code.md §D.6: fy = 91.1, h = 0.5, cy = 48.5, no pitch: a floor point 2 m ahead lands at
  // v = cy + fy * h / 2 = 71.275; 1.5 m at 78.87.
  CameraModel::Intrinsics k{51.3, 91.1, 48.3, 48.5, {}, 96, 96};
  CameraModel::Mount m{0.5, 0.0, 0.0, 0.0};
  const CameraModel cam(k, m);
  EXPECT_NEAR(cam.project_ground({2.0, 0.0})->v, 71.275, 1e-9);
  EXPECT_NEAR(cam.project_ground({1.5, 0.0})->v, 48.5 + 91.1 * 0.5 / 1.5, 1e-9);
  // Robot's left (+y) is image left (smaller u), about the principal point.
  EXPECT_LT(cam.project_ground({2.0, 0.5})->u, 48.3);
  EXPECT_NEAR(cam.project_ground({2.0, 0.0})->u, 48.3, 1e-12);
}

TEST(CameraModel, VisibilityRespectsImageBoundsAndCameraSide) {
  CameraModel::Intrinsics k{51.3, 91.1, 48.3, 48.5, {}, 96, 96};
  const CameraModel cam(k, CameraModel::Mount{0.5, 0.0, 0.0, 0.0});
  EXPECT_TRUE(cam.is_visible({2.0, 0.0}));
  EXPECT_FALSE(cam.is_visible({-2.0, 0.0}));   // behind
  EXPECT_FALSE(cam.is_visible({0.3, 0.0}));    // below the bottom row (too near)
  EXPECT_FALSE(cam.is_visible({2.0, 10.0}));   // far to the side
  EXPECT_FALSE(cam.project_ground({-1.0, 0.0}).has_value());
}

TEST(CameraModel, StrongDistortionDoesNotFoldFarPointsIntoView) {
  // Barrel distortion so strong that the radial polynomial turns over: a point far outside
  // the field of view would land back inside the image without the field-of-view check.
  CameraModel::Intrinsics k{50, 50, 48, 48, {-0.4, 0.0, 0.0, 0.0, 0.0}, 96, 96};
  const CameraModel cam(k, CameraModel::Mount{0.5, 0.0, 0.0, 0.0});
  const Point2 far_side{0.6, 3.0};
  const auto px = cam.project_ground(far_side);
  ASSERT_TRUE(px);
  EXPECT_FALSE(cam.is_visible(far_side));
}

TEST(CameraModel, ResizedScalesIntrinsicsAboutThePixelEdge) {
  const CameraModel cam = go2_like_camera();
  const CameraModel big = cam.resized(192, 192);
  const Point2 g{2.0, 0.3};
  const auto a = cam.project_ground(g), b = big.project_ground(g);
  EXPECT_NEAR(b->u, (a->u + 0.5) * 2 - 0.5, 1e-9);
  EXPECT_NEAR(b->v, (a->v + 0.5) * 2 - 0.5, 1e-9);
}

TEST(CameraModel, GroundJacobianMatchesFiniteDifferencesWithDistortionAndPitch) {
  const CameraModel cam = go2_like_camera();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> fwd(0.6, 6.0), lat(-2.5, 2.5);
  const double h = 1e-6;
  for (int i = 0; i < 400; ++i) {
    const Point2 g{fwd(rng), lat(rng)};
    const GroundProjection p = cam.project_ground_with_jacobian(g);
    ASSERT_TRUE(p.in_front);
    const Pixel px = *cam.project_ground(g);
    EXPECT_NEAR(p.pixel.u, px.u, 1e-12);
    EXPECT_NEAR(p.pixel.v, px.v, 1e-12);
    const Pixel xp = *cam.project_ground({g.x + h, g.y}), xm = *cam.project_ground({g.x - h, g.y});
    const Pixel yp = *cam.project_ground({g.x, g.y + h}), ym = *cam.project_ground({g.x, g.y - h});
    const double tol = 1e-5 * (1.0 + std::abs(p.du_dy) + std::abs(p.dv_dx));
    EXPECT_NEAR(p.du_dx, (xp.u - xm.u) / (2 * h), tol) << i;
    EXPECT_NEAR(p.dv_dx, (xp.v - xm.v) / (2 * h), tol) << i;
    EXPECT_NEAR(p.du_dy, (yp.u - ym.u) / (2 * h), tol) << i;
    EXPECT_NEAR(p.dv_dy, (yp.v - ym.v) / (2 * h), tol) << i;
    EXPECT_EQ(p.in_front && p.in_field_of_view && p.in_image, cam.is_visible(g)) << i;
  }
  // Straight ahead on a camera without distortion or pitch: v = cy + fy h / x, so
  // dv/dx = -fy h / x^2 and du/dy = -fx / x (robot left is image left).
  CameraModel::Intrinsics k{51.3, 91.1, 48.3, 48.5, {}, 96, 96};
  const CameraModel flat(k, CameraModel::Mount{0.5, 0.0, 0.0, 0.0});
  const GroundProjection p = flat.project_ground_with_jacobian({2.0, 0.0});
  EXPECT_NEAR(p.dv_dx, -91.1 * 0.5 / 4.0, 1e-12);
  EXPECT_NEAR(p.du_dy, -51.3 / 2.0, 1e-12);
  EXPECT_NEAR(p.du_dx, 0.0, 1e-12);
  EXPECT_NEAR(p.dv_dy, 0.0, 1e-12);
  EXPECT_FALSE(flat.project_ground_with_jacobian({-1.0, 0.0}).in_front);
  EXPECT_FALSE(flat.project_ground_with_jacobian({std::nan(""), 0.0}).in_front);
}

TEST(GroundProjector, MatchesProjectGroundAndVisibility) {
  const CameraModel cam = go2_like_camera();
  const GroundProjector fast(cam);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> x(-1.0, 6.0), y(-4.0, 4.0);
  int in_view = 0;
  for (int i = 0; i < 2000; ++i) {
    const Point2 g{x(rng), y(rng)};
    Pixel px;
    const GroundProjector::Result r = fast.project(g, px);
    const auto expected = cam.project_ground(g);
    ASSERT_EQ(r != GroundProjector::Result::kBehind, expected.has_value());
    if (!expected) continue;
    // Relative agreement: points near the camera plane project millions of pixels away.
    EXPECT_NEAR(px.u, expected->u, 1e-9 * std::max(1.0, std::abs(expected->u)));
    EXPECT_NEAR(px.v, expected->v, 1e-9 * std::max(1.0, std::abs(expected->v)));
    const bool inside = px.u >= -0.5 && px.u < 95.5 && px.v >= -0.5 && px.v < 95.5;
    EXPECT_EQ(r == GroundProjector::Result::kInFieldOfView && inside, cam.is_visible(g));
    in_view += cam.is_visible(g) ? 1 : 0;
  }
  EXPECT_GT(in_view, 100);
}

TEST(CameraModel, RejectsUnusableValues) {
  CameraModel::Intrinsics k{51.3, 91.1, 48.3, 48.5, {}, 96, 96};
  EXPECT_THROW(CameraModel(k, CameraModel::Mount{0.0, 0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(CameraModel(k, CameraModel::Mount{0.5, 0, 0, 2.0}), std::invalid_argument);
  k.fx = -1;
  EXPECT_THROW(CameraModel(k, CameraModel::Mount{0.5, 0, 0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace saferpath
