#include "tsm_parameters.h"

namespace saferpath::tsm {

const BoundParameters<ClassifierSettings>& classifier_parameters() {
  using S = ClassifierSettings;
  static const BoundParameters<S> bound = [] {
    BoundParameters<S> b;
    b.bind("blur_kernel", &S::blur_kernel, 5, "Gaussian smoothing kernel side (odd; 1 = no smoothing)")
        .unit("px")
        .range(1, 31);
    b.bind("blur_sigma", &S::blur_sigma, 0.0, "Gaussian sigma; 0 = from the kernel as OpenCV does (1.1 for 5x5)")
        .unit("px")
        .range(0.0, 20.0);
    b.bind("sobel_kernel", &S::sobel_kernel, 3, "Vertical Sobel aperture: 1, 3, 5 or 7").range(1, 7);
    b.bind("row_weight_offset", &S::row_weight_offset, 0.1, "Row weight w(row) = offset + slope * row / H, at the top row")
        .range(0.0, 10.0);
    b.bind("row_weight_slope", &S::row_weight_slope, 0.9, "Row weight increase from the top to the bottom row")
        .range(0.0, 10.0);
    b.bind("threshold_factor", &S::threshold_factor, 1.0, "Free where w*|g_y| >= factor * mean(w*|g_y|)")
        .greater_than(0.0);
    b.bind("bottom_rows", &S::bottom_rows, 1, "Rows at the image bottom forced traversable").unit("px").range(0, 4096);
    b.bind("min_gradient", &S::min_gradient, 1e-6,
           "Free also needs w*|g_y| > this, so a flat (constant-depth) frame is obstacle; 0 = official "
           "(a flat frame is all free)")
        .at_least(0.0);
    b.schema().add_check([](const Parameters& p) {
      if (p.get_int("blur_kernel") % 2 == 0) p.fail("blur_kernel", "must be odd");
      if (p.get_int("sobel_kernel") % 2 == 0) p.fail("sobel_kernel", "must be 1, 3, 5 or 7");
    });
    return b;
  }();
  return bound;
}

const BoundParameters<RefinementSettings>& refinement_parameters() {
  using S = RefinementSettings;
  static const BoundParameters<S> bound = [] {
    BoundParameters<S> b;
    b.bind("enabled", &S::enabled, true,
           "Refine the preliminary map (false = the official code's effectively unrefined map)");
    b.bind("side_edge_factor", &S::side_edge_factor, 1.0,
           "Pixels with |g_x| > |g_y| and w*|g_x| >= factor*tau are an obstacle's side edge (obstacle); 0 = off")
        .at_least(0.0);
    b.bind("jump_factor", &S::jump_factor, 3.0,
           "Pixels with |g_y| above factor * median |g_y| of the free pixels are a depth jump (obstacle); 0 = off")
        .at_least(0.0);
    b.bind("connect_to_bottom", &S::connect_to_bottom, true,
           "Free space must be 4-connected to the free pixels of the bottom row");
    b.bind("min_obstacle_fraction", &S::min_obstacle_fraction, 0.0005,
           "Obstacle components smaller than this fraction of the image area become free; 0 = off")
        .range(0.0, 0.1);
    return b;
  }();
  return bound;
}

const BoundParameters<ScoreSettings>& score_parameters() {
  using S = ScoreSettings;
  static const BoundParameters<S> bound = [] {
    BoundParameters<S> b;
    b.bind("boundary_offset", &S::boundary_offset, 0.5,
           "Pixels subtracted from each distance so the interpolated score is 0 midway between free and "
           "obstacle pixels (0 = official)")
        .unit("px")
        .range(0.0, 1.0);
    b.bind_enum("normalisation", &S::normalisation, "frame_max",
                {{"frame_max", S::Normalisation::kFrameMax}, {"fixed_scale", S::Normalisation::kFixedScale}},
                "frame_max: divide by the frame's largest |score| (official); fixed_scale: divide by distance_scale");
    b.bind("distance_scale", &S::distance_scale, 20.0, "Distance that maps to |score| = 1 with fixed_scale (clipped beyond)")
        .unit("px")
        .greater_than(0.0);
    return b;
  }();
  return bound;
}

const BoundParameters<TsmSettings>& tsm_parameters() {
  static const BoundParameters<TsmSettings> bound = [] {
    BoundParameters<TsmSettings> b;
    ParameterSchema& s = b.schema();
    s.add_plugin("depth", InterfaceKind::kDepth, "sim_depth", "Relative inverse depth estimator");
    s.add_int("map_width", 96, "Width of the score map; the depth image is resized to it (0 = the depth image's)")
        .unit("px")
        .range(0, 4096);
    s.add_int("map_height", 96, "Height of the score map (0 = the depth image's)").unit("px").range(0, 4096);
    b.include(classifier_parameters(), &TsmSettings::classifier);
    b.bind_section("refinement", refinement_parameters(), &TsmSettings::refinement,
                   "Refinement of the preliminary map by gradient analysis");
    b.include(score_parameters(), &TsmSettings::score);
    s.add_enum("out_of_view", "obstacle", {"obstacle", "free", "value"},
               "Score of points behind the camera or outside the image: +1, -1, or out_of_view_value");
    s.add_double("out_of_view_value", 1.0, "Score for out_of_view: value").range(-1.0, 1.0);
    s.add_enum("below_view", "bottom_row", {"bottom_row", "out_of_view", "free", "occupied", "value"},
               "Points in front of the camera but below the image (the blind zone, also beside the robot): read the "
               "clamped bottom row (forced traversable), score as out_of_view, -1 (free), +1 (occupied), or "
               "below_view_value");
    s.add_double("below_view_value", 1.0, "Score for below_view: value").range(-1.0, 1.0);
    s.add_bool("floor_under_robot", true,
               "bottom_row also covers the floor under the robot behind the camera (to the back of its footprint): "
               "the robot stands on it, so a tube station beside the robot never reads 'behind the camera' (false = "
               "from the camera plane forward only)");
    s.add_check([](const Parameters& p) {
      if ((p.get_int("map_width") == 0) != (p.get_int("map_height") == 0))
        p.fail("map_width", "map_width and map_height must both be 0 or both > 0");
    });
    return b;
  }();
  return bound;
}

ClassifierSettings classifier_defaults() { return classifier_parameters().defaults(); }
RefinementSettings refinement_defaults() { return refinement_parameters().defaults(); }
ScoreSettings score_defaults() { return score_parameters().defaults(); }

}  // namespace saferpath::tsm
