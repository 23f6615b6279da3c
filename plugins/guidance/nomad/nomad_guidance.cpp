// `nomad` guidance: NoMaD (goal-masked diffusion policy) through OpenCV DNN — navigation on a
// topological map, or goal-free exploration with the goal masked. The DDPM sampler runs here in
// C++ with seeded noise; S samples are returned, the first (official) or the safest on the
// frame's score field (the pipeline chooses) is refined. docs/algorithms.md, "Learned guidance".
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "action_decoding.h"
#include "context_queue.h"
#include "image_tensor.h"
#include "navigation_parameters.h"
#include "nomad_model.h"
#include "saferpath/guidance_source.h"
#include "saferpath/plugin.h"
#include "saferpath/random.h"
#include "topological_map.h"
#include "topomap_navigator.h"

namespace saferpath {
namespace {

// The pipeline's sample choice for a `sample_choice` value (first = sample 0 as proposed).
Guidance::SampleChoice sample_choice(const std::string& value) {
  if (value == "safest") return Guidance::SampleChoice::kSafest;
  if (value == "safest_feasible") return Guidance::SampleChoice::kSafestFeasible;
  return Guidance::SampleChoice::kAsProposed;
}

class NomadGuidance final : public GuidanceSource {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_path("model_dir", "",
               "Folder with the exported graphs encoder.onnx, unet.onnx and dist.onnx (tools/export_onnx.py; "
               "docs/models.md), or their TorchScript twins (.torchscript) for the torch back end")
        .required();
    models::add_backend_parameters(s);
    s.add_enum("mode", "navigate", {"navigate", "explore"},
               "navigate: follow the topological map (goal mask 0); explore: goal-free (goal mask 1; a topomap is "
               "ignored)");
    models::add_input_parameters(s, {96, 96, 3, 8});
    models::add_topomap_parameters(s);
    s.add_int("num_samples", 8, "S: action samples drawn per frame (the U-Net graph's batch)").range(1, 1024);
    s.add_int("diffusion_steps", 10, "DDPM timesteps (num_diffusion_iters; squaredcos_cap_v2 schedule)").range(1, 1000);
    s.add_doubles("action_min", {-2.5, -4.0}, "ACTION_STATS min of the per-step (dx, dy), model units").length(2, 2);
    s.add_doubles("action_max", {5.0, 4.0}, "ACTION_STATS max of the per-step (dx, dy), model units").length(2, 2);
    models::add_metric_parameters(s);
    s.add_enum("sample_choice", "first", {"first", "safest", "safest_feasible"},
               "first: refine sample 0 (official); safest: the pipeline refines the sample whose safety tube scores "
               "lowest on the frame's score field; safest_feasible: as safest, then the next safest until a "
               "refinement is feasible");
    s.add_check([](const Parameters& p) {
      for (std::size_t i = 0; i < 2; ++i)
        if (!(p.get_doubles("action_min")[i] < p.get_doubles("action_max")[i]))
          p.fail("action_max", "must be greater than action_min, element by element");
    });
    return s;
  }

  NomadGuidance(const Parameters& p, const PluginContext& context)
      : explore_(p.get_enum("mode") == "explore"),
        sample_choice_(sample_choice(p.get_enum("sample_choice"))),
        seed_(context.seed),
        queue_(static_cast<std::size_t>(p.get_int("context_size")),
               [size = models::input_size(p)](const cv::Mat& rgb) {
                 return models::image_planes(rgb, size, models::Resize::kArea);
               },
               static_cast<std::size_t>(p.get_int("context_stride"))),
        metric_(models::metric_settings(p, *context.robot)),
        logger_(context.logger) {
    for (int i = 0; i < 2; ++i) {
      stats_.min[static_cast<std::size_t>(i)] = p.get_doubles("action_min")[static_cast<std::size_t>(i)];
      stats_.max[static_cast<std::size_t>(i)] = p.get_doubles("action_max")[static_cast<std::size_t>(i)];
    }
    if (explore_ && p.has("topomap")) logger_.warn("mode explore: the topomap ", p.get_path("topomap"), " is not used");
    const std::string folder = explore_ ? "" : models::topomap_folder(p, context.mission);
    if (!explore_ && folder.empty())
      p.fail("mode", "navigate needs a topomap folder (the `topomap` parameter, or an experiment whose `topomap:` "
                     "section records one per trial), or use mode: explore");
    nomad::NomadShape shape;
    shape.image = models::input_size(p);
    shape.context = static_cast<std::size_t>(p.get_int("context_size"));
    shape.waypoints = static_cast<std::size_t>(p.get_int("waypoints"));
    shape.samples = static_cast<std::size_t>(p.get_int("num_samples"));
    model_ = std::make_unique<nomad::NomadModel>(p.get_path("model_dir"), shape,
                                                  static_cast<int>(p.get_int("diffusion_steps")),
                                                  models::backend_options(p));
    if (!explore_) {
      topomap_ = std::make_unique<models::TopologicalMap>(folder);
      for (std::size_t i = 0; i < topomap_->size(); ++i)
        node_planes_.push_back(models::image_planes(topomap_->node(i), shape.image, models::Resize::kArea));
      try {
        navigator_ = std::make_unique<models::TopomapNavigator>(topomap_->size(), models::topomap_settings(p),
                                                                models::SubgoalRule::kNomad);
      } catch (const std::invalid_argument& e) {
        p.fail("goal_node", std::string(e.what()) + " (topomap " + topomap_->folder() + ")");
      }
      odometry_ = models::odometry_navigator(p, *topomap_, metric_.scale);
    }
  }

  void reset() override {
    queue_.clear();
    if (navigator_) navigator_->reset();
    if (odometry_) odometry_->reset();
  }

  Guidance propose(const Observation& observation) override {
    Guidance g;
    if (odometry_ && !odometry_->anchored()) odometry_->anchor(observation.state.pose);
    queue_.push(observation);
    if (!queue_.ready()) {
      g.status = Guidance::Status::kNoGuidance;
      g.message = "context queue filling (" + std::to_string(queue_.size()) + " of " +
                  std::to_string(queue_.capacity()) + " frames)";
      return g;
    }
    const cv::Mat stack = models::stack_planes(queue_.frames());
    std::vector<float> condition;
    std::ostringstream m;
    if (explore_) {
      condition = model_->encode(stack, cv::Mat());
      m << "exploring (goal masked)";
    } else {
      // The context encoded against each node of the window (goal mask 0), each conditioning kept.
      models::RecordingWindow<std::vector<float>> window(
          [&](std::size_t node) { return model_->encode(stack, node_planes_.at(node)); },
          [&](const std::vector<float>& c) { return model_->distance(c); });
          const models::TopomapStep step = odometry_ ? odometry_->step(observation.state.pose) : navigator_->step(window);
      condition = window.output_for(step.subgoal);
      g.goal_reached = step.goal_reached;
      m << "closest node " << step.closest << " of " << navigator_->goal_node() << ", subgoal " << step.subgoal
        << ", distance " << step.distances[step.nearest - step.first];
    }
    // Each frame's noise is its own stream: the same frame gives the same samples whatever came before.
    nomad::SeededGaussian noise(derive_seed(seed_, "nomad/frame/" + std::to_string(observation.sequence)));
    const std::vector<float> actions = model_->sample(condition, noise);
    const std::size_t per_sample = 2 * model_->shape().waypoints;
    for (std::size_t k = 0; k < model_->shape().samples; ++k) {
      Trajectory t = models::to_metric(models::decode_nomad(actions.data() + k * per_sample, model_->shape().waypoints,
                                                            stats_),
                                       metric_.scale, metric_.dt);
      t.capture_pose = observation.state.pose;
      g.samples.push_back(std::move(t));
    }
    g.trajectory = g.samples.front();
    g.chosen_sample = 0;
    g.sample_choice = sample_choice_;
    g.message = m.str();
    if (logger_.enabled(LogLevel::kDebug)) logger_.debug("frame ", observation.sequence, ": ", g.message);
    return g;
  }

 private:
  bool explore_;
  Guidance::SampleChoice sample_choice_;
  std::uint64_t seed_;
  models::ContextQueue queue_;
  models::MetricSettings metric_;
  models::ActionStats stats_;
  Logger logger_;
  std::unique_ptr<nomad::NomadModel> model_;
  std::unique_ptr<models::TopologicalMap> topomap_;
  std::vector<cv::Mat> node_planes_;
  std::unique_ptr<models::TopomapNavigator> navigator_;
  std::unique_ptr<models::OdometryNavigator> odometry_;  // null: visual localisation
};

}  // namespace
}  // namespace saferpath

SAFERPATH_REGISTER_PLUGIN(saferpath::NomadGuidance, "nomad",
                          "NoMaD diffusion navigation policy: topological-map navigation or goal-free exploration, "
                          "S seeded DDPM samples (ONNX via OpenCV DNN)")
