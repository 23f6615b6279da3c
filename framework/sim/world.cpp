#include "saferpath/sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "prism_intersection.h"
#include "world_data.h"

namespace saferpath::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_obstacle(const Obstacle& o) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument("world: obstacle " + (o.source.empty() ? std::string("?") : o.source) + ": " + what);
  };
  if (!is_finite(o.centre) || !std::isfinite(o.yaw)) fail("centre and yaw must be finite");
  if (!(std::isfinite(o.height) && o.height > 0)) fail("height must be finite and > 0");
  if (o.shape == Obstacle::Shape::kBox) {
    if (!(std::isfinite(o.half_x) && o.half_x > 0 && std::isfinite(o.half_y) && o.half_y > 0))
      fail("box sizes must be finite and > 0");
  } else if (!(std::isfinite(o.radius) && o.radius > 0)) {
    fail("cylinder radius must be finite and > 0");
  }
}

// The footprint at `pose` as an obstacle outline, so outline_distance() applies.
Obstacle footprint_outline(const Pose2& pose, const Footprint& footprint) {
  if (footprint.shape == Footprint::Shape::kCircle)
    return Obstacle::cylinder(pose.position(), footprint.radius, 1.0, {}, Layer::kPrior);
  return Obstacle::box(pose.position(), footprint.length, footprint.width, pose.theta, 1.0, {}, Layer::kPrior);
}

}  // namespace

World::World() : data_(std::make_shared<Data>()) {}

World::World(Floor floor, Colour sky, std::vector<Obstacle> obstacles) {
  if (!(std::isfinite(floor.checker_size) && floor.checker_size > 0))
    throw std::invalid_argument("world: floor checker size must be finite and > 0");
  for (const Obstacle& o : obstacles) check_obstacle(o);
  auto data = std::make_shared<Data>();
  data->floor = floor;
  data->sky = sky;
  data->obstacles = std::move(obstacles);
  data->grid = detail::ObstacleGrid::build(data->obstacles);
  data_ = std::move(data);
}

const Floor& World::floor() const { return data_->floor; }
Colour World::sky() const { return data_->sky; }
const std::vector<Obstacle>& World::obstacles() const { return data_->obstacles; }

Bounds2 World::bounds(LayerSet layers) const {
  Bounds2 b;
  for (const Obstacle& o : data_->obstacles)
    if (layers.contains(o.layer)) b = b.united(o.bounds());
  return b;
}

double World::clearance(Point2 p, LayerSet layers) const {
  if (!is_finite(p)) return std::numeric_limits<double>::quiet_NaN();  // never "far from everything"
  const std::vector<detail::Prism>& prisms = data_->grid.prisms;
  return data_->grid.nearest(p, 0.0, layers, data_->obstacles, [&](std::uint32_t i) { return prisms[i].outline_distance(p); })
      .distance;
}

Nearest World::nearest_to_footprint(const Pose2& pose, const Footprint& footprint, LayerSet layers) const {
  if (!is_finite(pose)) return {std::numeric_limits<double>::quiet_NaN(), -1};
  if (footprint.shape == Footprint::Shape::kCircle) {
    const std::vector<detail::Prism>& prisms = data_->grid.prisms;
    Nearest n = data_->grid.nearest(pose.position(), 0.0, layers, data_->obstacles,
                                    [&](std::uint32_t i) { return prisms[i].outline_distance(pose.position()); });
    n.distance -= footprint.radius;
    return n;
  }
  const Obstacle outline = footprint_outline(pose, footprint);
  return data_->grid.nearest(pose.position(), footprint.circumscribed_radius(), layers, data_->obstacles,
                             [&](std::uint32_t i) { return outline_distance(outline, data_->obstacles[i]); });
}

double World::footprint_clearance(const Pose2& pose, const Footprint& footprint, LayerSet layers) const {
  return nearest_to_footprint(pose, footprint, layers).distance;
}

bool World::in_collision(const Pose2& pose, const Footprint& footprint, LayerSet layers) const {
  return !(footprint_clearance(pose, footprint, layers) > 0.0);  // NaN (non-finite pose) counts
}

std::optional<RayHit> World::cast_ray(const Vec3& o, const Vec3& d, double t_max, LayerSet layers) const {
  std::optional<RayHit> best;
  double best_t = t_max;
  if (d.z < 0.0) {
    const double t_floor = -o.z / d.z;
    if (t_floor >= 0.0 && t_floor <= best_t) {
      best = RayHit{t_floor, {0.0, 0.0, 1.0}, RayHit::kFloor};
      best_t = t_floor;
    }
  }
  const detail::ObstacleGrid& g = data_->grid;
  if (g.empty() || layers.empty()) return best;

  // Obstacles exist only for 0 <= z <= max_height: clip the ray to that slab.
  double t_lo = 0.0, t_hi = best_t;
  if (d.z > 0.0) t_hi = std::min(t_hi, (g.max_height - o.z) / d.z);
  if (o.z > g.max_height) {
    if (d.z >= 0.0) return best;
    t_lo = (g.max_height - o.z) / d.z;
  }
  // Clip to the grid's box.
  const double origin[2] = {o.x, o.y}, dir[2] = {d.x, d.y};
  const double lo[2] = {g.box.min.x, g.box.min.y}, hi[2] = {g.box.max.x, g.box.max.y};
  for (int k = 0; k < 2; ++k) {
    if (dir[k] == 0.0) {
      if (origin[k] < lo[k] || origin[k] > hi[k]) return best;
      continue;
    }
    double a = (lo[k] - origin[k]) / dir[k], b = (hi[k] - origin[k]) / dir[k];
    if (a > b) std::swap(a, b);
    t_lo = std::max(t_lo, a);
    t_hi = std::min(t_hi, b);
  }
  if (t_lo > t_hi) return best;

  // Amanatides–Woo traversal of the cells the 2-D ray crosses between t_lo and t_hi.
  int ix = g.column(o.x + t_lo * d.x), iy = g.row(o.y + t_lo * d.y);
  const int sx = d.x > 0.0 ? 1 : -1, sy = d.y > 0.0 ? 1 : -1;
  double next_x = kInf, next_y = kInf, delta_x = kInf, delta_y = kInf;
  if (d.x != 0.0) {
    next_x = (g.box.min.x + (ix + (d.x > 0.0 ? 1 : 0)) * g.cell - o.x) / d.x;
    delta_x = g.cell / std::abs(d.x);
  }
  if (d.y != 0.0) {
    next_y = (g.box.min.y + (iy + (d.y > 0.0 ? 1 : 0)) * g.cell - o.y) / d.y;
    delta_y = g.cell / std::abs(d.y);
  }
  for (;;) {
    for (const std::uint32_t* it = g.cell_begin(ix, iy); it != g.cell_end(ix, iy); ++it) {
      if (!layers.contains(g.layers[*it])) continue;
      double t = 0.0;
      Vec3 n;
      if (detail::intersect_prism(g.prisms[*it], o, d, t, n) && t < best_t) {
        best = RayHit{t, n, static_cast<int>(*it)};
        best_t = t;
      }
    }
    const double exit = std::min({next_x, next_y, t_hi});
    if (best_t <= exit || exit >= t_hi) break;
    if (next_x < next_y) {
      ix += sx;
      next_x += delta_x;
      if (ix < 0 || ix >= g.nx) break;
    } else {
      iy += sy;
      next_y += delta_y;
      if (iy < 0 || iy >= g.ny) break;
    }
  }
  return best;
}

}  // namespace saferpath::sim
