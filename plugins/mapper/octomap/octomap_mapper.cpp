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
    s.add_enum("source", "auto", {"auto", "depth", "ground_projection"},
               "Points fused into the map: depth = the observation's metric depth image (RGB-D camera, simulator); "
               "ground_projection = the floor projection of the current field's free-space boundary (monocular "
               "cameras with relative depth; flat floor); auto = depth when the frame has one, else ground_projection");
    s.add_double("resolution", 0.05, "Voxel edge").unit("m").range(0.01, 0.5);
    s.add_double("max_range", 4.0, "Rays are cut here: beyond, free up to the cut without a hit").unit("m").range(0.1, 50.0);
    s.add_double("band_min", 0.05, "Lowest height of what the robot can hit (below: the floor)").unit("m").range(0.0, 5.0);
    s.add_double("band_max", 0.5, "Highest height of what the robot can hit (above: overhangs it passes under)")
        .unit("m").range(0.0, 5.0);
    s.add_double("prob_hit", 0.7, "Occupancy probability of a voxel a ray ends in").range(0.51, 0.99);
    s.add_double("prob_miss", 0.4, "Occupancy probability of a voxel a ray passes through").range(0.01, 0.49);
    s.add_double("clamp_min", 0.12, "Lower occupancy clamp (how quickly a free voxel can turn occupied)").range(0.001, 0.499);
    s.add_double("clamp_max", 0.97, "Upper occupancy clamp (how quickly an occupied voxel can clear)").range(0.501, 0.999);
    s.add_double("occupancy_threshold", 0.5, "A voxel is occupied above this probability").range(0.01, 0.99);
    s.add_double("clearance_scale", 1.0,
                 "Clearance beyond a voxel's boundary that scores -1; with 1 m a score of -delta is a clearance of "
                 "delta metres")
        .unit("m").range(0.05, 5.0);
    s.add_double("max_clearance", 0.5,
                 "Clearances are computed up to this and reported as this beyond (the distance transform's work per "
                 "changed voxel grows with its square)")
        .unit("m").range(0.05, 5.0);
    s.add_double("window", 16.0, "Side of the square around the robot the distance transform covers (moves with it)")
        .unit("m").range(2.0, 200.0);
    s.add_double("field_radius", 3.0, "Half side of the square of memory each frame's field holds").unit("m").range(0.5, 50.0);
    s.add_int("pixel_stride", 2, "Depth source: every n-th pixel of every n-th row is a measurement").unit("px").range(1, 64);
    s.add_enum("depth_mode", "planar", {"planar", "volumetric"},
               "Depth source: planar = the image reduced to a level scan of the band (nearest band hit per "
               "azimuth), one voxel layer; volumetric = one 3-D ray per measurement over every layer of the band "
               "(keeps obstacle heights; 10-20x the voxels per frame)");
    s.add_enum("in_view", "max", {"max", "current"},
               "Inside the current view, where the memory knows the point too: the larger (more conservative) of "
               "the frame's score and the memory's, or the frame's alone (the memory then answers only outside the "
               "view)");
    s.add_enum("unobserved", "current", {"current", "free", "obstacle", "value"},
               "Points neither in view nor in the memory: the per-frame field's own value (its view policies), -1, "
               "+1, or unobserved_value");
    s.add_double("unobserved_value", 1.0, "Score for unobserved: value").range(-1.0, 1.0);
    s.add_path("write_maps", "",
               "Folder: each episode's map is written there as octomap_<n>.bt (octovis) when it ends; empty = none");
    s.add_check([](const Parameters& p) { checked(memory_settings(p), p); });
    return s;
  }

  OctomapMapper(const Parameters& p, const PluginContext& context)
      : inner_(context.create<TraversabilityMapper>(p.get_plugin("mapper"), "mapper")),
        settings_(memory_settings(p)),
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
  static MemorySettings memory_settings(const Parameters& p) {
    MemorySettings s;
    s.resolution = p.get_double("resolution");
    s.max_range = p.get_double("max_range");
    s.band_min = p.get_double("band_min");
    s.band_max = p.get_double("band_max");
    s.prob_hit = p.get_double("prob_hit");
    s.prob_miss = p.get_double("prob_miss");
    s.clamp_min = p.get_double("clamp_min");
    s.clamp_max = p.get_double("clamp_max");
    s.occupancy_threshold = p.get_double("occupancy_threshold");
    s.clearance_scale = p.get_double("clearance_scale");
    s.max_clearance = p.get_double("max_clearance");
    s.window = p.get_double("window");
    s.field_radius = p.get_double("field_radius");
    // The ground projection is a level scan too; only volumetric depth reads every layer.
    s.planar = !(p.get_enum("depth_mode") == "volumetric" && p.get_enum("source") != "ground_projection");
    return s;
  }

  // The cross-field rules, reported against the parameter that breaks them.
  static const MemorySettings& checked(const MemorySettings& s, const Parameters& p) {
    if (!(s.band_max - s.band_min >= s.resolution))
      p.fail("band_max", "must be at least one voxel (resolution) above band_min");
    if (!(s.clamp_min < s.occupancy_threshold && s.occupancy_threshold < s.clamp_max))
      p.fail("occupancy_threshold", "must lie strictly between clamp_min and clamp_max");
    if (s.window < 2.0 * (s.field_radius + s.max_clearance + s.resolution))
      p.fail("window", "must be at least 2 * (field_radius + max_clearance + resolution)");
    const double columns = std::pow(s.window / s.resolution + 1.0, 2.0);
    const double layers = (s.band_max - s.band_min) / s.resolution + 1.0;
    if (columns * layers > kMaxDistanceCells)
      p.fail("window", "(window / resolution)^2 * (band height / resolution) must stay below 1e7 distance cells "
                       "(24 bytes each): use a smaller window or a coarser resolution");
    return s;
  }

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

  static constexpr double kMaxDistanceCells = 1e7;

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
