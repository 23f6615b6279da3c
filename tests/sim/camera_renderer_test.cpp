// Ray-cast depth and colour against analytic answers, for a level pinhole camera and a
// pitched, distorted one.
#include "saferpath/sim/camera_renderer.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "sim_test_helpers.h"

namespace saferpath::sim {
namespace {

using testing::level_camera;
using testing::pitched_distorted_camera;

float depth_at(const RenderedFrame& f, int u, int v) { return f.depth.at<float>(v, u); }
cv::Vec3b rgb_at(const RenderedFrame& f, int u, int v) { return f.rgb.at<cv::Vec3b>(v, u); }

// The robot pose used throughout: away from the origin and turned, so the odom transform is
// exercised. Obstacles are placed in its frame with `ahead`.
const Pose2 kPose{1.0, -2.0, 0.6};
Point2 ahead(double x, double y) { return kPose.transform({x, y}); }

TEST(CameraRenderer, FloorDepthMatchesTheLevelCameraAnalytically) {
  const CameraModel cam = level_camera();
  const CameraRenderer renderer(cam);
  const RenderedFrame f = renderer.render(World(), kPose);
  ASSERT_EQ(f.rgb.type(), CV_8UC3);
  ASSERT_EQ(f.depth.type(), CV_32FC1);
  ASSERT_EQ(f.depth.cols, 96);
  // A floor point at depth Z is seen at v = cy + fy * h / Z (level camera, no distortion).
  for (int v = 49; v < 96; ++v) {
    for (int u : {0, 20, 48, 95}) {
      const double expected = 0.5 * 50.0 / (v - 48.0);
      EXPECT_NEAR(depth_at(f, u, v), expected, 1e-5 * expected) << u << "," << v;
    }
  }
  // At and above the horizon: sky.
  for (int v = 0; v <= 48; ++v) EXPECT_TRUE(std::isinf(depth_at(f, 10, v))) << v;
}

TEST(CameraRenderer, FloorDepthMatchesCameraModelBackprojectionWhenPitchedAndDistorted) {
  const CameraModel cam = pitched_distorted_camera();
  const CameraRenderer renderer(cam);
  const RenderedFrame f = renderer.render(World(), kPose);
  int checked = 0;
  for (int v = 0; v < 96; v += 3) {
    for (int u = 0; u < 96; u += 5) {
      const auto ground = cam.backproject({static_cast<double>(u), static_cast<double>(v)});
      if (!ground) {
        EXPECT_TRUE(std::isinf(depth_at(f, u, v)));
        continue;
      }
      const double expected = cam.robot_to_camera(ground->x, ground->y, 0.0)[2];
      if (expected > 150.0) continue;  // beyond the renderer's range
      EXPECT_NEAR(depth_at(f, u, v), expected, 2e-5 * expected) << u << "," << v;
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
}

TEST(CameraRenderer, BoxFaceStraightAheadHasTheAnalyticDepth) {
  // A box whose near face is the plane x = 2 of the robot frame.
  const World world({}, {}, {Obstacle::box(ahead(2.5, 0.0), 1.0, 4.0, kPose.theta, 2.0, {}, Layer::kPrior)});
  const RenderedFrame level = CameraRenderer(level_camera()).render(world, kPose);
  EXPECT_NEAR(depth_at(level, 48, 48), 2.0 - 0.1, 1e-6);  // camera 0.1 m forward of the origin
  // Every pixel whose level ray (1, -(u - cx)/fx, -(v - cy)/fy) meets the face below 2 m high.
  for (int v = 30; v < 60; v += 4)
    for (int u = 10; u < 90; u += 7) EXPECT_NEAR(depth_at(level, u, v), 1.9, 1e-5) << u << "," << v;

  const CameraModel cam = pitched_distorted_camera();
  const RenderedFrame pitched = CameraRenderer(cam).render(world, kPose);
  const double pitch = cam.mount().pitch;
  // The principal point looks along the optical axis (cos p, 0, -sin p).
  EXPECT_NEAR(depth_at(pitched, 48, 47), (2.0 - 0.08) / std::cos(pitch), 1e-5);
  // Other pixels: undistort independently, rotate by the documented mount, intersect x = 2,
  // and check that CameraModel projects the hit back onto the pixel.
  const auto& k = cam.intrinsics();
  const cv::Matx33d K(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const std::vector<double> dist(k.distortion.begin(), k.distortion.end());
  for (int v = 20; v < 70; v += 7) {
    for (int u = 5; u < 95; u += 9) {
      std::vector<cv::Point2d> in{{double(u), double(v)}}, out;
      cv::undistortPoints(in, out, K, dist, cv::noArray(), cv::noArray(),
                          cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-14));
      const double xn = out[0].x, yn = out[0].y, s = std::sin(pitch), c = std::cos(pitch);
      // Camera X = -y_robot; Y = (-sin p, 0, -cos p); Z = (cos p, 0, -sin p).
      const double rx = -yn * s + c, ry = -xn, rz = -yn * c - s;
      const double t = (2.0 - 0.08) / rx;
      const double hit_z = 0.40 + t * rz, hit_y = 0.03 + t * ry;
      if (hit_z < 0.0 || hit_z > 2.0 || std::abs(hit_y) > 2.0) continue;
      EXPECT_NEAR(depth_at(pitched, u, v), t, 1e-5 * t) << u << "," << v;
      const auto back = cam.project(2.0, hit_y, hit_z);
      ASSERT_TRUE(back.has_value());
      EXPECT_NEAR(back->u, u, 1e-6);
      EXPECT_NEAR(back->v, v, 1e-6);
    }
  }
}

TEST(CameraRenderer, CylinderDepthIsTheAnalyticCircleIntersection) {
  const double cx = 3.0, cy = 0.4, radius = 0.5;
  const World world({}, {}, {Obstacle::cylinder(ahead(cx, cy), radius, 1.5, {}, Layer::kPrior)});
  const RenderedFrame f = CameraRenderer(level_camera()).render(world, kPose);
  int hits = 0;
  for (int u = 0; u < 96; ++u) {
    // Level ray of column u on the horizon row: (1, -(u - 48)/50) per metre of depth, from x = 0.1.
    const double dy = -(u - 48.0) / 50.0;
    const double ox = 0.1 - cx, oy = -cy;
    const double a = 1.0 + dy * dy, b = ox + oy * dy, c = ox * ox + oy * oy - radius * radius;
    const double disc = b * b - a * c;
    if (disc < 1e-9) {
      if (disc < -1e-9) {
        EXPECT_TRUE(std::isinf(depth_at(f, u, 48))) << u;
      }
      continue;
    }
    const double t = (-b - std::sqrt(disc)) / a;
    EXPECT_NEAR(depth_at(f, u, 48), t, 1e-5 * t) << u;
    ++hits;
  }
  EXPECT_GE(hits, 10);
}

TEST(CameraRenderer, RaysPassOverShortObstacles) {
  // A 0.2 m high box from 2 m to 2.5 m ahead; the camera is 0.5 m high.
  const World world({}, {}, {Obstacle::box(ahead(2.25, 0.0), 0.5, 3.0, kPose.theta, 0.2, {}, Layer::kPrior)});
  const RenderedFrame f = CameraRenderer(level_camera()).render(world, kPose);
  EXPECT_TRUE(std::isinf(depth_at(f, 48, 48)));  // horizon: over the box into the sky
  // Row 53: slope 0.1, z = 0.31 at the face and 0.26 at its back: passes over, floor at 5 m.
  EXPECT_NEAR(depth_at(f, 48, 53), 5.0, 1e-5);
  // Row 58: slope 0.2, z = 0.12 at the face (x = 2, depth 1.9): hits it.
  EXPECT_NEAR(depth_at(f, 48, 58), 1.9, 1e-5);
}

TEST(CameraRenderer, ObstaclePixelHasItsColourAndTheSkyItsOwn) {
  const Colour red{200, 40, 30};
  const World world({}, {12, 34, 56}, {Obstacle::box(ahead(2.5, 0.0), 1.0, 1.0, kPose.theta, 2.0, red, Layer::kPrior)});
  RenderOptions flat;
  flat.ambient = 1.0;
  flat.diffuse = 0.0;
  const RenderedFrame f = CameraRenderer(level_camera(), flat).render(world, kPose);
  EXPECT_EQ(rgb_at(f, 48, 48), cv::Vec3b(200, 40, 30));  // RGB order
  EXPECT_EQ(rgb_at(f, 48, 0), cv::Vec3b(12, 34, 56));    // sky above the box
  EXPECT_TRUE(std::isinf(depth_at(f, 48, 0)));

  // With the default light, the face (normal pointing back at the robot) gets the shade
  // ambient + diffuse * max(0, n . l) in every channel.
  const RenderOptions lit;
  const RenderedFrame g = CameraRenderer(level_camera(), lit).render(world, kPose);
  const Vec3 l = lit.light_direction;
  const double len = std::sqrt(l.x * l.x + l.y * l.y + l.z * l.z);
  const double nx = -std::cos(kPose.theta), ny = -std::sin(kPose.theta);
  const double factor = lit.ambient + lit.diffuse * std::max(0.0, (nx * l.x + ny * l.y) / len);
  const cv::Vec3b px = rgb_at(g, 48, 48);
  EXPECT_EQ(px[0], std::lround(200 * factor));
  EXPECT_EQ(px[1], std::lround(40 * factor));
  EXPECT_EQ(px[2], std::lround(30 * factor));
}

TEST(CameraRenderer, FloorShowsTheCheckerboard) {
  World world(Floor{{200, 200, 200}, {50, 50, 50}, 1.0}, {}, {});
  RenderOptions flat;
  flat.ambient = 1.0;
  flat.diffuse = 0.0;
  const Pose2 origin{0.05, 0.05, 0.0};  // the camera sits at x = 0.15, y = 0.05
  const RenderedFrame f = CameraRenderer(level_camera(), flat).render(world, origin);
  // Row 73: depth 1.0, so x = 1.15 (square floor(1.15) + floor(0.05) = 1, odd); row 60: depth
  // 25/12 ≈ 2.08, x = 2.23 (even).
  EXPECT_EQ(rgb_at(f, 48, 73), cv::Vec3b(50, 50, 50));
  EXPECT_EQ(rgb_at(f, 48, 60), cv::Vec3b(200, 200, 200));
}

TEST(CameraRenderer, ReusesTheFrameBuffers) {
  const CameraRenderer renderer(level_camera());
  RenderedFrame f;
  renderer.render(World(), kPose, f);
  const uchar* rgb = f.rgb.data;
  const uchar* depth = f.depth.data;
  renderer.render(World(), {0, 0, 0}, f);
  EXPECT_EQ(f.rgb.data, rgb);
  EXPECT_EQ(f.depth.data, depth);
}

}  // namespace
}  // namespace saferpath::sim
