#include "memory_parameters.h"

#include <cmath>

namespace saferpath::octomap_memory {
namespace {

// The distance transform's cells (24 bytes each) beyond which a window is refused.
constexpr double kMaxDistanceCells = 1e7;

}  // namespace

const BoundParameters<MemorySettings>& memory_parameters() {
  using S = MemorySettings;
  static const BoundParameters<S> bound = [] {
    BoundParameters<S> b;
    ParameterSchema& s = b.schema();
    s.add_enum("source", "auto", {"auto", "depth", "ground_projection"},
               "Points fused into the map: depth = the observation's metric depth image (RGB-D camera, simulator); "
               "ground_projection = the floor projection of the current field's free-space boundary (monocular "
               "cameras with relative depth; flat floor); auto = depth when the frame has one, else ground_projection");
    b.bind("resolution", &S::resolution, 0.05, "Voxel edge").unit("m").range(0.01, 0.5);
    b.bind("max_range", &S::max_range, 4.0, "Rays are cut here: beyond, free up to the cut without a hit")
        .unit("m")
        .range(0.1, 50.0);
    b.bind("band_min", &S::band_min, 0.05, "Lowest height of what the robot can hit (below: the floor)")
        .unit("m")
        .range(0.0, 5.0);
    b.bind("band_max", &S::band_max, 0.5, "Highest height of what the robot can hit (above: overhangs it passes under)")
        .unit("m")
        .range(0.0, 5.0);
    b.bind("prob_hit", &S::prob_hit, 0.7, "Occupancy probability of a voxel a ray ends in").range(0.51, 0.99);
    b.bind("prob_miss", &S::prob_miss, 0.4, "Occupancy probability of a voxel a ray passes through").range(0.01, 0.49);
    b.bind("clamp_min", &S::clamp_min, 0.12, "Lower occupancy clamp (how quickly a free voxel can turn occupied)")
        .range(0.001, 0.499);
    b.bind("clamp_max", &S::clamp_max, 0.97, "Upper occupancy clamp (how quickly an occupied voxel can clear)")
        .range(0.501, 0.999);
    b.bind("occupancy_threshold", &S::occupancy_threshold, 0.5, "A voxel is occupied above this probability")
        .range(0.01, 0.99);
    b.bind("clearance_scale", &S::clearance_scale, 1.0,
           "Clearance beyond a voxel's boundary that scores -1; with 1 m a score of -delta is a clearance of "
           "delta metres")
        .unit("m")
        .range(0.05, 5.0);
    b.bind("max_clearance", &S::max_clearance, 0.5,
           "Clearances are computed up to this and reported as this beyond (the distance transform's work per "
           "changed voxel grows with its square)")
        .unit("m")
        .range(0.05, 5.0);
    b.bind("window", &S::window, 16.0, "Side of the square around the robot the distance transform covers (moves with it)")
        .unit("m")
        .range(2.0, 200.0);
    b.bind("field_radius", &S::field_radius, 3.0, "Half side of the square of memory each frame's field holds")
        .unit("m")
        .range(0.5, 50.0);
    s.add_int("pixel_stride", 2, "Depth source: every n-th pixel of every n-th row is a measurement").unit("px").range(1, 64);
    s.add_enum("depth_mode", "planar", {"planar", "volumetric"},
               "Depth source: planar = the image reduced to a level scan of the band (nearest band hit per "
               "azimuth), one voxel layer; volumetric = one 3-D ray per measurement over every layer of the band "
               "(keeps obstacle heights; 10-20x the voxels per frame)");
    // The ground projection is a level scan too; only volumetric depth reads every layer.
    b.derive([](const Parameters& p, S& m) {
      m.planar = !(p.get_enum("depth_mode") == "volumetric" && p.get_enum("source") != "ground_projection");
    });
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
    // The cross-field rules, reported against the parameter that breaks them.
    s.add_check([](const Parameters& p) {
      const double resolution = p.get_double("resolution"), band_min = p.get_double("band_min"),
                   band_max = p.get_double("band_max"), window = p.get_double("window");
      if (!(band_max - band_min >= resolution)) p.fail("band_max", "must be at least one voxel (resolution) above band_min");
      const double threshold = p.get_double("occupancy_threshold");
      if (!(p.get_double("clamp_min") < threshold && threshold < p.get_double("clamp_max")))
        p.fail("occupancy_threshold", "must lie strictly between clamp_min and clamp_max");
      if (window < 2.0 * (p.get_double("field_radius") + p.get_double("max_clearance") + resolution))
        p.fail("window", "must be at least 2 * (field_radius + max_clearance + resolution)");
      const double columns = std::pow(window / resolution + 1.0, 2.0);
      const double layers = (band_max - band_min) / resolution + 1.0;
      if (columns * layers > kMaxDistanceCells)
        p.fail("window", "(window / resolution)^2 * (band height / resolution) must stay below 1e7 distance cells "
                         "(24 bytes each): use a smaller window or a coarser resolution");
    });
    return b;
  }();
  return bound;
}

MemorySettings memory_defaults() { return memory_parameters().defaults(); }

}  // namespace saferpath::octomap_memory
