// `octomap` mapper: a per-frame mapper (by default `tsm`) for what the camera sees now, plus a
// metric memory of everything it has seen: an octomap::OcTree in the odometry frame fused every
// frame with ray clearing, and a DynamicEDTOctomap distance transform over the robot's height
// band. The field is a metric signed clearance where the memory knows the floor, combined
// conservatively with the current frame inside the view (docs/algorithms.md, "Metric memory").
// A step beyond the paper, whose TSM has no memory.
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "memory_parameters.h"
#include "occupancy_memory.h"
#include "octomap_score_field.h"
#include "saferpath/plugin.h"
#include "saferpath/traversability_mapper.h"
#include "scan_sources.h"

namespace saferpath {
namespace {

using octomap_memory::MemorySettings;

class OctomapMapper final : public TraversabilityMapper {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_plugin("mapper", InterfaceKind::kMapper, "tsm", "The per-frame mapper for what the camera sees now");
    s.append(octomap_memory::memory_parameters().schema());
    return s;
  }

  OctomapMapper(const Parameters& p, const PluginContext& context)
      : inner_(context.create<TraversabilityMapper>(p.get_plugin("mapper"), "mapper")),
        settings_(octomap_memory::memory_parameters().read(p)),
        memory_(settings_),
        depth_scanner_(context.robot->camera, static_cast<int>(p.get_int("pixel_stride")), settings_.band_min,
                       settings_.band_max, settings_.max_range,
                       settings_.planar ? std::optional<double>(memory_.planar_height()) : std::nullopt),
        ground_scanner_(context.robot->camera, memory_.planar_height(), settings_.max_range),
        source_(p.get_enum("source")),
        unobserved_(unobserved_policy(p)),
        in_view_(p.get_enum("in_view") == "max" ? octomap_memory::InViewFusion::kMax
                                                : octomap_memory::InViewFusion::kCurrent),
        write_maps_(p.get_path("write_maps")),
        logger_(context.logger) {}

  ~OctomapMapper() override {
    try {
      write_map();
    } catch (...) {  // a destructor must not throw; write_map() logs its own failures
    }
  }

  void reset() override {
    write_map();
    inner_->reset();
    memory_.clear();
    frames_ = 0;
  }

  std::shared_ptr<const ScoreField> map(const Observation& observation) override {
    std::shared_ptr<const ScoreField> current = inner_->map(observation);
    if (current == nullptr) throw std::runtime_error("octomap: the per-frame mapper returned no field");
    const Pose2& pose = observation.state.pose;
    if (!is_finite(pose)) throw std::runtime_error("octomap: the frame's odometry pose is not finite");
    const bool use_depth = source_ == "depth" || (source_ == "auto" && !observation.depth.empty());
    if (use_depth && observation.depth.empty())
      throw std::runtime_error("octomap: source is depth, but the frame has no depth image");
    const octomap_memory::Scan scan =
        use_depth ? depth_scanner_.scan(observation.depth, pose) : ground_scanner_.scan(current->image(), pose);
    memory_.insert(scan.origin, scan.hits, scan.free_ends);
    octomap_memory::MetricGrid grid = memory_.snapshot(pose.position());
    ++frames_;
    std::ostringstream description;
    description << "octomap " << (use_depth ? "depth" : "ground projection") << " (" << scan.hits.size() << " hits, "
                << memory_.tree().size() << " nodes) + " << current->describe();
    if (logger_.enabled(LogLevel::kDebug)) logger_.debug("frame ", observation.sequence, ": ", description.str());
    return std::make_shared<const octomap_memory::OctomapScoreField>(std::move(current), pose, std::move(grid),
                                                                    unobserved_, description.str(), in_view_);
  }

 private:
  static octomap_memory::UnobservedPolicy unobserved_policy(const Parameters& p) {
    octomap_memory::UnobservedPolicy u;
    const std::string& mode = p.get_enum("unobserved");
    if (mode == "current") return u;
    u.kind = octomap_memory::UnobservedPolicy::Kind::kValue;
    u.value = mode == "free" ? -1.0 : mode == "obstacle" ? 1.0 : p.get_double("unobserved_value");
    return u;
  }

  // Writes the episode's map when asked to and there is one.
  void write_map() {
    if (write_maps_.empty() || frames_ == 0) return;
    std::error_code error;
    std::filesystem::create_directories(write_maps_, error);
    const std::string path = (std::filesystem::path(write_maps_) / ("octomap_" + std::to_string(episode_) + ".bt")).string();
    ++episode_;
    if (error || !memory_.write_binary(path)) logger_.warn("could not write the map to ", path);
  }


  std::unique_ptr<TraversabilityMapper> inner_;
  MemorySettings settings_;
  octomap_memory::OccupancyMemory memory_;
  octomap_memory::DepthScanner depth_scanner_;
  octomap_memory::GroundBoundaryScanner ground_scanner_;
  std::string source_;
  octomap_memory::UnobservedPolicy unobserved_;
  octomap_memory::InViewFusion in_view_;
  std::string write_maps_;
  Logger logger_;
  std::size_t frames_ = 0;
  std::size_t episode_ = 0;
};

}  // namespace
}  // namespace saferpath

SAFERPATH_REGISTER_PLUGIN(saferpath::OctomapMapper, "octomap",
                          "A per-frame mapper plus a metric OctoMap memory (ray-cleared, distance-transformed) of "
                          "everything the camera saw")
