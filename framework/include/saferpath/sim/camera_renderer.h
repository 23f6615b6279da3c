#pragma once
// Ray-cast rendering of a simulated world through the robot's camera.

#include <vector>

#include <opencv2/core/mat.hpp>

#include "saferpath/camera_model.h"
#include "saferpath/geometry.h"
#include "saferpath/sim/world.h"

namespace saferpath::sim {

// Lighting and range of the renderer. Shaded colour = surface colour × (ambient + diffuse ×
// max(0, normal · light)), clamped to [0, 255]; the sky is not shaded.
struct RenderOptions {
  Vec3 light_direction{0.35, 0.25, 0.9};  // towards the light, world frame; normalised on use
  double ambient = 0.4;                   // >= 0
  double diffuse = 0.6;                   // >= 0
  double max_range = 200.0;               // metres of depth (along the optical axis); farther = sky
  LayerSet layers = LayerSet::all();      // the layers that are drawn (the real world: all)
};

// One rendered frame at the camera's resolution.
struct RenderedFrame {
  cv::Mat rgb;    // CV_8UC3, RGB channel order
  cv::Mat depth;  // CV_32FC1, metres along the optical axis; +inf where the sky is seen
};

// Renders RGB and metric depth by casting one ray per pixel centre. The rays are the
// camera's: pixels are undistorted with cv::undistortPoints (as CameraModel::backproject
// does) and rotated through the mount, once, at construction.
//
// Thread-safety: immutable after construction; render() is const and may run concurrently
// (each call writes only the frame it is given).
class CameraRenderer {
 public:
  // Throws std::invalid_argument for negative lighting terms or a non-positive max_range.
  explicit CameraRenderer(const CameraModel& camera, RenderOptions options = {});

  const CameraModel& camera() const { return camera_; }
  const RenderOptions& options() const { return options_; }

  // Renders `world` seen from the robot at `odom_pose` (world frame) into `frame`, reusing its
  // buffers when they already have the right size and type (so a loop does not allocate).
  void render(const World& world, const Pose2& odom_pose, RenderedFrame& frame) const;

  // The same, into a new frame.
  RenderedFrame render(const World& world, const Pose2& odom_pose) const;

  // The cached ray of pixel (u, v) in the robot frame, scaled so that its component along the
  // optical axis is 1 (so a hit at ray parameter t has depth t). For tests and tools.
  Vec3 pixel_ray(int u, int v) const;

 private:
  CameraModel camera_;
  RenderOptions options_;
  Vec3 light_;              // normalised light direction
  std::vector<Vec3> rays_;  // robot frame, row-major, one per pixel
};

}  // namespace saferpath::sim
