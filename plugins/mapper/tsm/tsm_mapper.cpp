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
#include "tsm_parameters.h"
#include "tsm_score_field.h"

namespace saferpath {
namespace {

class TsmMapper final : public TraversabilityMapper {
 public:
  static ParameterSchema schema() { return tsm::tsm_parameters().schema(); }

  TsmMapper(const Parameters& p, const PluginContext& context)
      : TsmMapper(p, context, tsm::tsm_parameters().read(p)) {}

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
  TsmMapper(const Parameters& p, const PluginContext& context, const tsm::TsmSettings& stages)
      : depth_(context.create<DepthEstimator>(p.get_plugin("depth"), "depth")),
        camera_(context.robot->camera),
        map_width_(static_cast<int>(p.get_int("map_width"))),
        map_height_(static_cast<int>(p.get_int("map_height"))),
        classifier_(stages.classifier),
        refinement_(stages.refinement),
        signed_score_(stages.score),
        policy_(view_policy(p, *context.robot)),
        logger_(context.logger) {}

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
