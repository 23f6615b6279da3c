#pragma once
// Helpers of the TSM and sim_depth tests: plugin creation through the registry, and
// synthetic scenes (floor, boxes, a far wall) rendered from the CameraModel geometry so the
// ground truth (which pixels see the floor) is known exactly.

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "../support/plugin_factory.h"
#include "saferpath/camera_model.h"
#include "saferpath/config_validation.h"
#include "saferpath/plugin_registry.h"

namespace saferpath::test {

// The Go2 camera of configs/robots/go2.yaml without distortion (the renderer inverts the
// pinhole directly): 96x96, 0.40 m high, 0.08 m forward, pitched down 10 degrees.
inline CameraModel scene_camera(int width = 96, int height = 96) {
  CameraModel::Intrinsics k{58.3434, 58.3434, 47.5, 47.5, {}, 96, 96};
  const CameraModel cam(k, CameraModel::Mount{0.40, 0.08, 0.0, 0.1745});
  return (width == 96 && height == 96) ? cam : cam.resized(width, height);
}

// An axis-aligned box standing on the floor, robot frame, metres.
struct Box {
  double x0, x1, y0, y1, height;
};

struct Scene {
  std::vector<Box> boxes;
  double wall_x = 6.0;  // a wall across the view at this distance (<= 0: none, open floor)
};

struct RenderedScene {
  cv::Mat depth;  // CV_32FC1, metres along the optical axis, +inf where nothing is hit
  cv::Mat floor;  // CV_8UC1, 255 where the pixel sees the floor (ground truth free space)
};

// Ray casting of `scene` through the undistorted pinhole `camera`.
inline RenderedScene render(const CameraModel& camera, const Scene& scene) {
  const auto& k = camera.intrinsics();
  const auto& m = camera.mount();
  const double c = std::cos(m.pitch), s = std::sin(m.pitch);
  const double inf = std::numeric_limits<double>::infinity();
  RenderedScene out{cv::Mat(k.height, k.width, CV_32FC1), cv::Mat(k.height, k.width, CV_8UC1)};
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const double xn = (u - k.cx) / k.fx, yn = (v - k.cy) / k.fy;
      // Ray direction (robot frame) with unit optical-axis component: t is the depth Z.
      const double dx = -s * yn + c, dy = -xn, dz = -c * yn - s;
      const double ox = m.x_offset, oy = m.y_offset, oz = m.height;
      double best = inf;
      bool floor = false;
      if (dz < 0) {
        best = oz / -dz;
        floor = true;
      }
      if (scene.wall_x > 0 && dx > 0) {
        const double t = (scene.wall_x - ox) / dx;
        if (t < best) best = t, floor = false;
      }
      for (const Box& b : scene.boxes) {
        double t0 = 0.0, t1 = inf;
        const double o[3] = {ox, oy, oz}, d[3] = {dx, dy, dz};
        const double lo[3] = {b.x0, b.y0, 0.0}, hi[3] = {b.x1, b.y1, b.height};
        bool hit = true;
        for (int a = 0; a < 3 && hit; ++a) {
          if (std::abs(d[a]) < 1e-12) {
            hit = o[a] >= lo[a] && o[a] <= hi[a];
            continue;
          }
          double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta);
          t1 = std::min(t1, tb);
          hit = t0 <= t1;
        }
        if (hit && t0 > 0 && t0 < best) best = t0, floor = false;
      }
      out.depth.at<float>(v, u) = static_cast<float>(best);
      out.floor.at<unsigned char>(v, u) = floor ? 255 : 0;
    }
  }
  return out;
}

// One box 1.2-1.6 m ahead, 0.6 m wide, 0.25 m high, in front of a wall at 6 m.
inline Scene box_scene() { return Scene{{Box{1.2, 1.6, -0.3, 0.3, 0.25}}, 6.0}; }


// Intersection over union of two 8-bit masks (non-zero = set).
inline double iou(const cv::Mat& a, const cv::Mat& b) {
  const int both = cv::countNonZero(a & b), either = cv::countNonZero(a | b);
  return either == 0 ? 1.0 : static_cast<double>(both) / either;
}

}  // namespace saferpath::test
