#pragma once
// Pinhole camera with OpenCV's 5-coefficient distortion, mounted on the robot.

#include <array>
#include <optional>

#include "saferpath/geometry.h"
#include "saferpath/lens_model.h"

namespace saferpath {

// A pixel position: u right, v down, pixel centres at integer coordinates.
struct Pixel {
  double u = 0.0;
  double v = 0.0;
};

// A ground point's pixel together with its derivatives and visibility facts, from one pass.
struct GroundProjection {
  Pixel pixel;                // valid only when in_front
  double du_dx = 0.0, du_dy = 0.0;  // d u / d (x, y), pixels per metre (robot frame)
  double dv_dx = 0.0, dv_dy = 0.0;  // d v / d (x, y), pixels per metre
  bool in_front = false;          // depth along the optical axis > 1e-6 m (as project())
  bool in_field_of_view = false;  // undistorted radius within the image's field of view
  // True when the pixel lies inside [-0.5, width-0.5) x [-0.5, height-0.5); with in_front
  // and in_field_of_view this is exactly CameraModel::is_visible().
  bool in_image = false;
};

// Plain double arithmetic in the shape of the lane operations, for lens_model.h's templates.
struct ScalarArithmetic {
  using D = double;
  static double set(double v) { return v; }
  static double add(double a, double b) { return a + b; }
  static double mul(double a, double b) { return a * b; }
};

// Intrinsics, distortion and mounting of the robot's camera.
//
// Mounting: the optical centre sits at (x_offset, y_offset, mount_height) in the robot frame
// (x forward, y left, z up). With pitch = 0 the optical axis points along robot x; positive
// pitch tilts it down toward the floor. Camera axes follow OpenCV: X right, Y down, Z along
// the optical axis. Distortion is OpenCV's (k1, k2, p1, p2, k3) Brown–Conrady model, applied
// exactly as cv::projectPoints does.
//
// Thread-safety: immutable after construction; all methods are const and thread-safe.
class CameraModel {
 public:
  struct Intrinsics {
    double fx = 1.0, fy = 1.0;  // focal lengths, pixels
    double cx = 0.0, cy = 0.0;  // principal point, pixels
    std::array<double, 5> distortion{};  // k1, k2, p1, p2, k3
    int width = 1, height = 1;           // image size, pixels
  };
  struct Mount {
    double height = 0.0;    // metres above the ground plane, > 0
    double x_offset = 0.0;  // metres forward of the robot origin
    double y_offset = 0.0;  // metres left of the robot origin
    double pitch = 0.0;     // radians, positive = looking down
  };

  CameraModel() = default;
  // Throws std::invalid_argument when a value is unusable (non-positive focal length or size,
  // non-positive mount height, |pitch| >= pi/2, non-finite numbers).
  CameraModel(const Intrinsics& intrinsics, const Mount& mount);

  const Intrinsics& intrinsics() const { return intrinsics_; }
  // The intrinsics and distortion as lens_model.h's plain data.
  const LensCoefficients& lens() const { return lens_; }
  const Mount& mount() const { return mount_; }
  int width() const { return intrinsics_.width; }
  int height() const { return intrinsics_.height; }

  // A point in robot-frame coordinates (metres, z up) expressed in the camera optical frame.
  std::array<double, 3> robot_to_camera(double x, double y, double z) const;

  // The inverse of robot_to_camera(): a point of the camera optical frame (X right, Y down,
  // Z along the optical axis, metres) in robot-frame coordinates (x forward, y left, z up).
  std::array<double, 3> camera_to_robot(double X, double Y, double Z) const;

  // Projects a robot-frame 3-D point to a pixel. nullopt when the point is not in front of the
  // camera (depth along the optical axis <= 1e-6 m). The pixel may lie outside the image.
  std::optional<Pixel> project(double x, double y, double z) const;

  // Projects a ground point (z = 0) given in the robot frame. See project().
  std::optional<Pixel> project_ground(Point2 ground) const { return project(ground.x, ground.y, 0.0); }

  // Projects a ground point (z = 0, robot frame) like project_ground() and, in the same pass,
  // the exact Jacobian d(u, v)/d(x, y) through the mount (offsets, height, pitch) and the full
  // 5-coefficient distortion, plus the visibility tests of is_visible(). When the point is not
  // in front of the camera only `in_front` (false) is meaningful. Never throws; non-finite
  // input gives in_front = false.
  GroundProjection project_ground_with_jacobian(Point2 ground) const;

  // The ground-plane point (robot frame) seen at `pixel`. nullopt when the pixel's ray does not
  // hit the ground in front of the camera (at or above the horizon). Undistorts with OpenCV.
  std::optional<Point2> backproject(Pixel pixel) const;

  // True when the ground point projects strictly in front of the camera, inside the image
  // ([-0.5, width-0.5) x [-0.5, height-0.5)), and within the field of view of the undistorted
  // image, so that strong distortion cannot fold far-away points back into the frame.
  bool is_visible(Point2 ground) const;

  // The camera's blind zone in front of the robot: the nearest floor distance (robot-frame x,
  // metres) it sees, taken as the farthest back-projection of the bottom image row's pixel
  // centres (with distortion that row is a curve on the floor). 0 when the bottom row sees no
  // floor (at or above the horizon).
  double nearest_visible_floor() const;

  // The same camera for images resized to width x height (intrinsics scaled per axis).
  CameraModel resized(int width, int height) const;

  // Squared radius, in normalised (undistorted) image coordinates, of the image's field of
  // view (with a 5 % margin): the bound is_visible() applies.
  double field_of_view_radius2() const { return max_normalized_radius2_; }

 private:
  Intrinsics intrinsics_;
  LensCoefficients lens_;  // intrinsics_ in lens_model.h's form
  Mount mount_;
  // Rows are the camera X, Y, Z axes in robot coordinates.
  std::array<double, 9> rotation_{1, 0, 0, 0, 1, 0, 0, 0, 1};
  double max_normalized_radius2_ = 0.0;  // squared radius of the undistorted image corners
};

// The projection of ground points (z = 0, robot frame) to pixels, inlined for tight loops
// (score-field look-ups run tens of thousands of times per frame). For ground points the map
// robot (x, y) -> camera (X, Y, Z) is affine, so it is precomputed; results equal
// CameraModel::project_ground() to rounding. Immutable; thread-safe.
class GroundProjector {
 public:
  enum class Result { kBehind, kOutsideFieldOfView, kInFieldOfView };

  explicit GroundProjector(const CameraModel& camera);

  // Computes the pixel of `ground` unless it is behind the camera (kBehind: `pixel` untouched).
  // kOutsideFieldOfView: in front, but beyond the undistorted field of view (the pixel is
  // computed, but distortion makes it unreliable there). The pixel may lie outside the image.
  Result project(Point2 ground, Pixel& pixel) const {
    const double* a = c_.a;
    const double X = a[0] * ground.x + a[1] * ground.y + a[2];
    const double Y = a[3] * ground.x + a[4] * ground.y + a[5];
    const double Z = a[6] * ground.x + a[7] * ground.y + a[8];
    if (!(Z > 1e-6)) return Result::kBehind;  // also NaN
    const double inv = 1.0 / Z;
    const LensPoint<ScalarArithmetic> p = through_lens(lens_, X * inv, Y * inv);
    pixel.u = p.u;
    pixel.v = p.v;
    return p.r2 <= c_.fov_r2 ? Result::kInFieldOfView : Result::kOutsideFieldOfView;
  }

  // The constants of the map, for vectorised callers (the TSM's batch look-up), which evaluate
  // the same expressions in the same order as project() (lens_model.h) to get its values.
  const GroundProjectionCoefficients& coefficients() const { return c_; }

 private:
  GroundProjectionCoefficients c_;
  LensTerms<ScalarArithmetic> lens_;
};

}  // namespace saferpath
