// World::from_parameters and World::load_file: world files → World.
#include <cmath>
#include <stdexcept>
#include <string>

#include "saferpath/config_node.h"
#include "saferpath/config_validation.h"
#include "saferpath/parameters.h"
#include "saferpath/random.h"
#include "saferpath/sim/randomiser.h"
#include "saferpath/sim/world.h"
#include "saferpath/sim/world_schema.h"

namespace saferpath::sim {
namespace {

Colour colour_of(const Parameters& p, const std::string& name) {
  const std::vector<double>& c = p.get_doubles(name);
  auto channel = [](double v) { return static_cast<std::uint8_t>(std::lround(v)); };
  return {channel(c[0]), channel(c[1]), channel(c[2])};
}

Point2 point_of(const Parameters& p, const std::string& name) {
  const std::vector<double>& v = p.get_doubles(name);
  return {v[0], v[1]};
}

Layer layer_of(const Parameters& p) { return p.get_enum("layer") == "prior" ? Layer::kPrior : Layer::kUnseen; }

void add_wall(const Parameters& p, const std::string& source, std::vector<Obstacle>& out) {
  std::vector<Point2> points = p.get_points("points");
  if (p.get_bool("closed")) points.push_back(points.front());
  const double thickness = p.get_double("thickness");
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const Point2 a = points[k], b = points[k + 1], d = b - a;
    const double length = norm(d);
    if (!(length > 0.0)) p.fail("points", "consecutive wall points must differ (segment " + std::to_string(k) + ")");
    // Extending every segment by half the thickness at both ends closes the corners.
    Obstacle o = Obstacle::box(0.5 * (a + b), length + thickness, thickness, std::atan2(d.y, d.x),
                               p.get_double("height"), colour_of(p, "colour"), layer_of(p));
    o.source = source + ".segment" + std::to_string(k);
    out.push_back(o);
  }
}

RandomiserSpec spec_of(const Parameters& p) {
  RandomiserSpec s;
  s.shape = p.get_enum("kind") == "box" ? Obstacle::Shape::kBox : Obstacle::Shape::kCylinder;
  s.count = static_cast<int>(p.get_int("count"));
  const std::vector<Point2>& region = p.get_points("region");
  s.region = {region[0], region[1]};
  if (s.region.empty()) p.fail("region", "must be [[x_min, y_min], [x_max, y_max]] with min <= max");
  auto range = [&](const char* name, double& lo, double& hi) {
    const std::vector<double>& r = p.get_doubles(name);
    if (r[0] > r[1]) p.fail(name, "must be a range [lo, hi] with lo <= hi");
    lo = r[0], hi = r[1];
  };
  range("size_x", s.size_x_lo, s.size_x_hi);
  range("size_y", s.size_y_lo, s.size_y_hi);
  range("yaw", s.yaw_lo, s.yaw_hi);
  range("radius", s.radius_lo, s.radius_hi);
  range("height", s.height_lo, s.height_hi);
  s.min_spacing = p.get_double("min_spacing");
  for (const Parameters& k : p.get_section_list("keep_clear"))
    s.keep_clear.push_back({point_of(k, "centre"), k.get_double("radius")});
  s.colour = colour_of(p, "colour");
  s.layer = layer_of(p);
  s.max_attempts = static_cast<int>(p.get_int("max_attempts"));
  return s;
}

}  // namespace

World World::from_parameters(const Parameters& world, std::uint64_t seed) {
  const Parameters& f = world.get_section("floor");
  Floor floor{colour_of(f, "colour"), colour_of(f, "checker_colour"), f.get_double("checker_size")};

  std::vector<Obstacle> obstacles;
  const auto& boxes = world.get_section_list("boxes");
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Parameters& b = boxes[i];
    const std::vector<double>& size = b.get_doubles("size");
    Obstacle o = Obstacle::box(point_of(b, "centre"), size[0], size[1], b.get_double("yaw"), b.get_double("height"),
                               colour_of(b, "colour"), layer_of(b));
    o.source = "boxes[" + std::to_string(i) + "]";
    obstacles.push_back(o);
  }
  const auto& cylinders = world.get_section_list("cylinders");
  for (std::size_t i = 0; i < cylinders.size(); ++i) {
    const Parameters& c = cylinders[i];
    Obstacle o = Obstacle::cylinder(point_of(c, "centre"), c.get_double("radius"), c.get_double("height"),
                                    colour_of(c, "colour"), layer_of(c));
    o.source = "cylinders[" + std::to_string(i) + "]";
    obstacles.push_back(o);
  }
  const auto& walls = world.get_section_list("walls");
  for (std::size_t i = 0; i < walls.size(); ++i) add_wall(walls[i], "walls[" + std::to_string(i) + "]", obstacles);

  const std::size_t fixed_count = obstacles.size();
  std::vector<Obstacle> randomised;
  const auto& randomisers = world.get_section_list("randomisers");
  for (std::size_t i = 0; i < randomisers.size(); ++i) {
    const Parameters& r = randomisers[i];
    const RandomiserSpec spec = spec_of(r);
    // Spacing applies among all randomised obstacles, and to the fixed ones on request.
    std::vector<Obstacle> avoid = randomised;
    if (r.get_bool("avoid_fixed")) avoid.insert(avoid.end(), obstacles.begin(), obstacles.begin() + fixed_count);
    const std::string source = "randomisers[" + std::to_string(i) + "]";
    try {
      const std::vector<Obstacle> drawn =
          draw_obstacles(spec, derive_seed(seed, "world/randomisers/" + std::to_string(i)), avoid, source);
      randomised.insert(randomised.end(), drawn.begin(), drawn.end());
    } catch (const std::runtime_error& e) {
      if (dynamic_cast<const ConfigError*>(&e) != nullptr) throw;
      r.fail("count", std::string(e.what()) + " (seed " + std::to_string(seed) + ")");
    }
  }
  obstacles.insert(obstacles.end(), randomised.begin(), randomised.end());
  return World(floor, colour_of(world, "sky_colour"), std::move(obstacles));
}

World World::load_file(const std::string& path, std::uint64_t seed) {
  const Parameters p = ParameterValidator(nullptr).validate_or_throw(ConfigLoader().load_file(path), world_schema());
  return from_parameters(p, seed);
}

}  // namespace saferpath::sim
