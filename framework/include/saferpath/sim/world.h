#pragma once
// A simulated world: textured floor, sky and extruded obstacles on two layers, with an
// acceleration grid for clearance queries and ray casts.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "saferpath/geometry.h"
#include "saferpath/robot_description.h"
#include "saferpath/sim/obstacle.h"
#include "saferpath/sim/ray.h"

namespace saferpath {
class Parameters;
}

namespace saferpath::sim {

// The floor plane z = 0: a checkerboard of two colours with square cells.
struct Floor {
  Colour colour{150, 150, 150};
  Colour checker_colour{110, 110, 110};
  double checker_size = 0.5;  // metres, edge of one checker square, > 0
};

// The nearest obstacle to a query and the signed distance to it.
struct Nearest {
  double distance = 0.0;  // metres; +inf when no obstacle of the queried layers exists
  int obstacle = -1;      // index into World::obstacles(); -1 when none
};

// An immutable world. Cheap to copy (copies share the data); all queries are const and
// thread-safe, so one world can serve every method's trial in parallel.
class World {
 public:
  // An empty world (default floor and sky, no obstacles).
  World();
  // A world of the given obstacles. Throws std::invalid_argument for unusable obstacles
  // (non-finite values, non-positive sizes or heights) or a non-positive checker size.
  World(Floor floor, Colour sky, std::vector<Obstacle> obstacles);

  // Builds the world from a validated world section (see world_schema()), drawing every
  // randomiser from `seed` (stream "world/randomisers/<index>" via derive_seed), so equal seeds
  // give equal worlds. Throws ConfigError with the value's file:line:column for values a schema
  // cannot check (e.g. a region with min > max, a randomiser that cannot place its obstacles).
  static World from_parameters(const Parameters& world, std::uint64_t seed);

  // Loads, validates (strictly, against world_schema()) and builds the world file `path`.
  // Throws ConfigError (file:line:column) for unreadable files, YAML or schema errors.
  static World load_file(const std::string& path, std::uint64_t seed);

  const Floor& floor() const;
  Colour sky() const;
  // Every obstacle, fixed ones first in file order (boxes, cylinders, walls — each wall
  // segment is one box), then randomised ones in randomiser order.
  const std::vector<Obstacle>& obstacles() const;
  // Bounding rectangle of the obstacles of `layers` (empty when there are none).
  Bounds2 bounds(LayerSet layers = LayerSet::all()) const;

  // 2-D signed distance (metres) from `p` (world frame) to the nearest obstacle outline of
  // `layers`: > 0 outside, < 0 inside. +inf when there is no such obstacle. Exact. A
  // non-finite `p` gives NaN (so it never reads as "far from everything").
  double clearance(Point2 p, LayerSet layers = LayerSet::all()) const;

  // 2-D signed distance (metres) between the robot `footprint` at `pose` (world frame) and
  // the nearest obstacle of `layers`: > 0 apart, 0 touching, < 0 overlapping (minus the
  // penetration depth). +inf when there is no such obstacle. Exact when apart. A non-finite
  // pose gives NaN.
  double footprint_clearance(const Pose2& pose, const Footprint& footprint, LayerSet layers = LayerSet::all()) const;

  // footprint_clearance() together with the index of the nearest obstacle.
  Nearest nearest_to_footprint(const Pose2& pose, const Footprint& footprint, LayerSet layers = LayerSet::all()) const;

  // True when the footprint at `pose` overlaps or touches an obstacle of `layers`
  // (footprint_clearance <= 0), and for a non-finite pose.
  bool in_collision(const Pose2& pose, const Footprint& footprint, LayerSet layers = LayerSet::all()) const;

  // Casts the ray origin + t * direction, t in (0, t_max], against the floor plane (when the
  // ray descends) and the obstacles of `layers`; obstacles are solid prisms from z = 0 to
  // their height, so a ray may pass over a short one. Returns the first hit, or nullopt (sky)
  // when nothing is hit before t_max. A ray starting inside an obstacle hits it at t = 0.
  // `direction` need not be unit length; it must be finite and non-zero.
  std::optional<RayHit> cast_ray(const Vec3& origin, const Vec3& direction, double t_max,
                                 LayerSet layers = LayerSet::all()) const;

  struct Data;  // implementation detail (framework/sim/world_data.h)

 private:
  std::shared_ptr<const Data> data_;
};

}  // namespace saferpath::sim
