#pragma once
// Pictures of one planning frame, as in the paper's figures: the camera image with the score
// map blended in and the guidance and refined trajectories projected onto the floor, beside a
// top-down view of what the score field says around the robot.

#include <opencv2/core/mat.hpp>

#include "saferpath/camera_model.h"
#include "saferpath/pipeline.h"

namespace saferpath {

// How the overlay is drawn.
struct OverlayStyle {
  int camera_scale = 4;            // the camera panel is the image enlarged this many times
  double score_opacity = 0.45;     // weight of the score colours blended over the camera image
  int top_view_size = 0;           // side of the top-down panel in pixels; 0 = the camera panel's height
  double top_view_ahead = 3.0;     // metres shown ahead of the robot in the top-down panel
  double top_view_behind = 0.5;    // metres shown behind it
  bool draw_samples = true;        // alternative guidance samples (e.g. NoMaD's), thin grey
  bool draw_text = true;           // a caption: frame, action, reason, refinement status
};

// The colour of a score in [-1, 1] (BGR): free space green, brighter the farther from
// obstacles; obstacles red; the boundary (0) dark. Non-finite values are magenta.
cv::Vec3b score_colour(double score);

// Draws `frame` (what the pipeline produced for `rgb`, all trajectories in the robot frame at
// capture) over `rgb` (CV_8UC3, RGB order, the camera's resolution; `camera` is the robot's
// camera). Left panel: the camera image enlarged, the field's image() (when it is an
// image-space map, i.e. non-empty) blended in, the guidance (yellow), its samples (grey) and
// the refined trajectory (green when feasible, red when not) projected onto the floor. Right
// panel: the field sampled on a robot-frame grid (x forward up the panel, y left to the left),
// the same trajectories, the robot's footprint, and the camera's field of view. A caption gives
// the frame number, the decision and the refinement status. Returns a BGR image for
// cv::imwrite / cv::VideoWriter; its size depends only on the camera and the style.
// Never throws for a failed frame (null field, empty trajectories): those parts are left out.
// Throws std::invalid_argument when `rgb` is not CV_8UC3 of the camera's size.
cv::Mat draw_frame_overlay(const cv::Mat& rgb, const CameraModel& camera, const RobotDescription& robot,
                           const FrameReport& frame, const OverlayStyle& style = {});

}  // namespace saferpath
