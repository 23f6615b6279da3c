#pragma once
// The two sources of points the `octomap` mapper fuses (docs/algorithms.md, "Metric memory"):
// a metric depth image, and — for monocular cameras whose depth has no scale — the ground-plane
// projection of the per-frame field's free-space boundary, a "visual laser scan".

#include <array>
#include <optional>
#include <vector>

#include <octomap/Pointcloud.h>
#include <opencv2/core/mat.hpp>

#include "saferpath/camera_model.h"
#include "saferpath/geometry.h"

namespace saferpath::octomap_memory {

// One scan in the odometry frame: rays from `origin` to each hit (free, then occupied) and to
// each free end (free, no hit).
struct Scan {
  octomap::point3d origin;
  octomap::Pointcloud hits;
  octomap::Pointcloud free_ends;
};

// A metric depth image (CV_32FC1, metres along the optical axis) through the robot's camera.
// Every `stride`-th pixel of every `stride`-th row is a measurement: a finite positive depth
// whose point lies in the height band [band_min, band_max] (robot z) is a hit; one below it
// (the floor) or above it is free space along its line of sight; +inf (nothing within the
// sensor's range, e.g. the sky) is free space cut at `max_range`; NaN, zero and negative depths
// are no measurement and skipped.
//   Volumetric scans (no planar height): one ray per measurement, in 3-D.
//   Planar scans (a planar height): the image reduced to a level scan, as a laser scanner at
//   that height would see the band: the measurements are binned by azimuth (one bin per used
//   column); a bin's hit is its nearest band hit (horizontal range), else its free extent is
//   the farthest horizontal range its lines of sight stay in the band. Ten to twenty times fewer
//   voxels per frame than the volumetric rays; what is lost is the height of obstacles.
// Thread-safety: one thread at a time (caches the pixel rays per image size).
class DepthScanner {
 public:
  DepthScanner(const CameraModel& camera, int stride, double band_min, double band_max, double max_range,
               std::optional<double> planar_height);
  // `pose`: the robot's odometry pose at capture. Throws std::invalid_argument for a depth image
  // that is not CV_32FC1.
  Scan scan(const cv::Mat& depth, const Pose2& pose);

 private:
  // Undistorted normalised coordinates of the used pixel centres of a width x height image,
  // with their robot-frame directions and azimuth bins.
  void prepare(int width, int height);
  Scan volumetric(const cv::Mat& depth, const Pose2& pose) const;
  Scan planar(const cv::Mat& depth, const Pose2& pose) const;

  CameraModel camera_;
  int stride_;
  double band_min_, band_max_, max_range_;
  std::optional<double> planar_height_;
  int rays_width_ = 0, rays_height_ = 0;
  struct Ray {
    cv::Point pixel;
    double xn, yn;             // undistorted normalised image coordinates
    std::array<double, 3> d;   // robot-frame direction with unit optical-axis component
    int bin;                   // azimuth bin (planar scans)
  };
  std::vector<Ray> rays_;
  int bins_ = 0;
  double azimuth_min_ = 0.0, azimuth_step_ = 1.0;
};

// The free-space boundary of a per-frame score image (CV_32FC1 in image space, negative =
// free, as the `tsm` field's image) projected to the floor through the camera. Per column, from
// the bottom row up: the floor is free up to the first non-free pixel, whose lower edge's floor
// point is a hit; a column free to its top is free up to the top edge's floor point. A boundary
// or top edge at or above the horizon makes the column a free ray cut at `max_range`. All rays
// run level at `scan_height` from above the camera's floor point: a flat floor is assumed.
// Thread-safety: one thread at a time.
class GroundBoundaryScanner {
 public:
  GroundBoundaryScanner(const CameraModel& camera, double scan_height, double max_range);
  // Throws std::invalid_argument for an empty or non-CV_32FC1 image.
  Scan scan(const cv::Mat& score_image, const Pose2& pose);

 private:
  const CameraModel& camera_for(int width, int height);

  CameraModel camera_;
  std::optional<CameraModel> sized_;
  double scan_height_, max_range_;
};

}  // namespace saferpath::octomap_memory
