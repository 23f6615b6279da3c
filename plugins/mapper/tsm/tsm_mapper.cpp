// `tsm` mapper: the paper's Traversability Score Mapper. Relative inverse depth from a `depth:`
// sub-plugin -> preliminary free-space map -> refinement -> signed Euclidean distance score,
// looked up through the robot's camera (docs/algorithms.md, "`tsm` mapper and `sim_depth`").
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "free_space_classifier.h"
#include "free_space_refinement.h"
#include "saferpath/depth_estimator.h"
#include "saferpath/plugin.h"
#include "saferpath/traversability_mapper.h"
#include "signed_score.h"
#include "tsm_score_field.h"

namespace saferpath {
namespace {

ParameterSchema refinement_schema() {
  ParameterSchema s;
  s.add_bool("enabled", true, "Refine the preliminary map (false = the official code's effectively unrefined map)");
  s.add_double("side_edge_factor", 1.0,
               "Pixels with |g_x| > |g_y| and w*|g_x| >= factor*tau are an obstacle's side edge (obstacle); 0 = off")
      .at_least(0.0);
  s.add_double("jump_factor", 3.0,
               "Pixels with |g_y| above factor * median |g_y| of the free pixels are a depth jump (obstacle); 0 = off")
      .at_least(0.0);
  s.add_bool("connect_to_bottom", true, "Free space must be 4-connected to the free pixels of the bottom row");
  s.add_double("min_obstacle_fraction", 0.0005,
               "Obstacle components smaller than this fraction of the image area become free; 0 = off")
      .range(0.0, 0.1);
  return s;
}

class TsmMapper final : public TraversabilityMapper {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_plugin("depth", InterfaceKind::kDepth, "sim_depth", "Relative inverse depth estimator");
    s.add_int("map_width", 96, "Width of the score map; the depth image is resized to it (0 = the depth image's)")
        .unit("px").range(0, 4096);
    s.add_int("map_height", 96, "Height of the score map (0 = the depth image's)").unit("px").range(0, 4096);
    s.add_int("blur_kernel", 5, "Gaussian smoothing kernel side (odd; 1 = no smoothing)").unit("px").range(1, 31);
    s.add_double("blur_sigma", 0.0, "Gaussian sigma; 0 = from the kernel as OpenCV does (1.1 for 5x5)")
        .unit("px").range(0.0, 20.0);
    s.add_int("sobel_kernel", 3, "Vertical Sobel aperture: 1, 3, 5 or 7").range(1, 7);
    s.add_double("row_weight_offset", 0.1, "Row weight w(row) = offset + slope * row / H, at the top row").range(0.0, 10.0);
    s.add_double("row_weight_slope", 0.9, "Row weight increase from the top to the bottom row").range(0.0, 10.0);
    s.add_double("threshold_factor", 1.0, "Free where w*|g_y| >= factor * mean(w*|g_y|)").greater_than(0.0);
    s.add_int("bottom_rows", 1, "Rows at the image bottom forced traversable").unit("px").range(0, 4096);
    s.add_double("min_gradient", 1e-6,
                 "Free also needs w*|g_y| > this, so a flat (constant-depth) frame is obstacle; 0 = official "
                 "(a flat frame is all free)")
        .at_least(0.0);
    s.add_section("refinement", refinement_schema(), "Refinement of the preliminary map by gradient analysis");
    s.add_double("boundary_offset", 0.5,
                 "Pixels subtracted from each distance so the interpolated score is 0 midway between free and "
                 "obstacle pixels (0 = official)")
        .unit("px").range(0.0, 1.0);
    s.add_enum("normalisation", "frame_max", {"frame_max", "fixed_scale"},
               "frame_max: divide by the frame's largest |score| (official); fixed_scale: divide by distance_scale");
    s.add_double("distance_scale", 20.0, "Distance that maps to |score| = 1 with fixed_scale (clipped beyond)")
        .unit("px").greater_than(0.0);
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
      if (p.get_int("blur_kernel") % 2 == 0) p.fail("blur_kernel", "must be odd");
      if (p.get_int("sobel_kernel") % 2 == 0) p.fail("sobel_kernel", "must be 1, 3, 5 or 7");
    });
    return s;
  }

  TsmMapper(const Parameters& p, const PluginContext& context)
      : depth_(context.create<DepthEstimator>(p.get_plugin("depth"), "depth")),
        camera_(context.robot->camera),
        map_width_(static_cast<int>(p.get_int("map_width"))),
        map_height_(static_cast<int>(p.get_int("map_height"))),
        classifier_(classifier_settings(p)),
        refinement_(refinement_settings(p.get_section("refinement"))),
        signed_score_(score_settings(p)),
        policy_(view_policy(p, *context.robot)),
        logger_(context.logger) {}

  std::shared_ptr<const ScoreField> map(const Observation& observation) override {
    const cv::Mat disparity = depth_->estimate(observation);
    if (disparity.empty() || disparity.type() != CV_32FC1)
      throw std::runtime_error("tsm: the depth estimator returned an empty or non-CV_32FC1 image");
    const cv::Mat* input = &disparity;
    if (map_width_ > 0 && (disparity.cols != map_width_ || disparity.rows != map_height_)) {
      const bool shrinking = map_width_ * map_height_ < disparity.cols * disparity.rows;
      cv::resize(disparity, resized_, cv::Size(map_width_, map_height_), 0, 0,
                 shrinking ? cv::INTER_AREA : cv::INTER_LINEAR);
      input = &resized_;
    }
    classifier_.classify(*input, free_mask_);
    refinement_.refine(classifier_, free_mask_);
    cv::Mat score;  // a new image per frame: earlier fields stay valid
    signed_score_.compute(free_mask_, score);
    const std::string description = describe(score);
    if (logger_.enabled(LogLevel::kDebug)) logger_.debug("frame ", observation.sequence, ": ", description);
    const CameraModel& camera = camera_for(score.cols, score.rows);
    return std::make_shared<const tsm::TsmScoreField>(std::move(score), camera, policy_, description);
  }

 private:
  static tsm::ClassifierSettings classifier_settings(const Parameters& p) {
    tsm::ClassifierSettings s;
    s.blur_kernel = static_cast<int>(p.get_int("blur_kernel"));
    s.blur_sigma = p.get_double("blur_sigma");
    s.sobel_kernel = static_cast<int>(p.get_int("sobel_kernel"));
    s.row_weight_offset = p.get_double("row_weight_offset");
    s.row_weight_slope = p.get_double("row_weight_slope");
    s.threshold_factor = p.get_double("threshold_factor");
    s.bottom_rows = static_cast<int>(p.get_int("bottom_rows"));
    s.min_gradient = p.get_double("min_gradient");
    return s;
  }
  static tsm::RefinementSettings refinement_settings(const Parameters& p) {
    tsm::RefinementSettings s;
    s.enabled = p.get_bool("enabled");
    s.side_edge_factor = p.get_double("side_edge_factor");
    s.jump_factor = p.get_double("jump_factor");
    s.connect_to_bottom = p.get_bool("connect_to_bottom");
    s.min_obstacle_fraction = p.get_double("min_obstacle_fraction");
    return s;
  }
  static tsm::ScoreSettings score_settings(const Parameters& p) {
    tsm::ScoreSettings s;
    s.normalisation = p.get_enum("normalisation") == "fixed_scale" ? tsm::ScoreSettings::Normalisation::kFixedScale
                                                                   : tsm::ScoreSettings::Normalisation::kFrameMax;
    s.distance_scale = p.get_double("distance_scale");
    s.boundary_offset = p.get_double("boundary_offset");
    return s;
  }
  static tsm::ViewPolicy view_policy(const Parameters& p, const RobotDescription& robot) {
    tsm::ViewPolicy v;
    const std::string& mode = p.get_enum("out_of_view");
    v.out_of_view_value = mode == "obstacle" ? 1.0 : mode == "free" ? -1.0 : p.get_double("out_of_view_value");
    const std::string& below = p.get_enum("below_view");
    v.below_view_reads_bottom_row = below == "bottom_row";
    if (below == "free") v.below_view_value = -1.0;
    if (below == "occupied") v.below_view_value = 1.0;
    if (below == "value") v.below_view_value = p.get_double("below_view_value");
    if (p.get_bool("floor_under_robot"))
      v.near_floor_behind = robot.footprint.shape == Footprint::Shape::kCircle ? robot.footprint.radius
                                                                               : 0.5 * robot.footprint.length;
    return v;
  }

  // The robot's camera for a map of width x height (cached while the size stays the same).
  const CameraModel& camera_for(int width, int height) {
    if (!map_camera_ || map_camera_->width() != width || map_camera_->height() != height)
      map_camera_ = (camera_.width() == width && camera_.height() == height) ? camera_ : camera_.resized(width, height);
    return *map_camera_;
  }

  static std::string describe(const cv::Mat& score) {
    std::ostringstream out;
    out << "tsm " << score.cols << "x" << score.rows;
    return out.str();
  }

  std::unique_ptr<DepthEstimator> depth_;
  CameraModel camera_;
  std::optional<CameraModel> map_camera_;
  int map_width_, map_height_;
  tsm::FreeSpaceClassifier classifier_;
  tsm::FreeSpaceRefinement refinement_;
  tsm::SignedScore signed_score_;
  tsm::ViewPolicy policy_;
  Logger logger_;
  cv::Mat resized_, free_mask_;  // reused between frames
};

}  // namespace
}  // namespace saferpath

SAFERPATH_REGISTER_PLUGIN(saferpath::TsmMapper, "tsm",
                          "Traversability Score Mapper: signed distance score from relative inverse depth")
