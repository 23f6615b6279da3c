#include "saferpath/experiment/procedural_worlds.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <iomanip>
#include <random>
#include <sstream>

#include "saferpath/random.h"

namespace saferpath::experiment {
namespace {

using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
int uniform_int(Rng& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
int random_sign(Rng& rng) { return uniform_int(rng, 0, 1) == 0 ? -1 : 1; }

struct Rgb {
  int r, g, b;
};

Rgb random_colour(Rng& rng, int lo, int hi) { return {uniform_int(rng, lo, hi), uniform_int(rng, lo, hi), uniform_int(rng, lo, hi)}; }

Rgb shifted(const Rgb& c, int by) {
  const auto clamp = [](int v) { return std::clamp(v, 0, 255); };
  return {clamp(c.r + by), clamp(c.g + by), clamp(c.b + by)};
}

std::string yaml_colour(const Rgb& c) {
  return "[" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + "]";
}

// A box or cylinder placed by the generator (every one has its own colour).
struct Placed {
  bool box = true;
  Point2 centre;
  double size_x = 0.3, size_y = 0.3, yaw = 0.0, radius = 0.2, height = 0.6;
  Rgb colour{};
  // Radius of the disc that contains the outline.
  double reach() const { return box ? 0.5 * std::hypot(size_x, size_y) : radius; }
};

// Builds the scene document.
class SceneText {
 public:
  explicit SceneText(Rng& rng) {
    const Rgb floor = random_colour(rng, 70, 200);
    const int contrast = uniform_int(rng, 15, 55) * random_sign(rng);
    out_ << std::setprecision(6);
    out_ << "floor: {colour: " << yaml_colour(floor) << ", checker_colour: " << yaml_colour(shifted(floor, contrast))
         << ", checker_size: " << uniform(rng, 0.25, 1.2) << "}\n";
    out_ << "sky_colour: " << yaml_colour(random_colour(rng, 150, 245)) << "\n";
  }
  void name(const std::string& n) { header_ = "name: " + n + "\n"; }
  void wall(const std::vector<Point2>& points, double height, const Rgb& colour) {
    std::ostringstream w;
    w << std::setprecision(6) << "  - {points: [";
    for (std::size_t i = 0; i < points.size(); ++i) w << (i ? ", " : "") << "[" << points[i].x << ", " << points[i].y << "]";
    w << "], thickness: 0.1, height: " << height << ", colour: " << yaml_colour(colour) << "}\n";
    walls_ += w.str();
  }
  void obstacle(const Placed& p) {
    std::ostringstream o;
    o << std::setprecision(6);
    if (p.box) {
      o << "  - {centre: [" << p.centre.x << ", " << p.centre.y << "], size: [" << p.size_x << ", " << p.size_y
        << "], yaw: " << p.yaw << ", height: " << p.height << ", colour: " << yaml_colour(p.colour) << "}\n";
      boxes_ += o.str();
    } else {
      o << "  - {centre: [" << p.centre.x << ", " << p.centre.y << "], radius: " << p.radius << ", height: " << p.height
        << ", colour: " << yaml_colour(p.colour) << "}\n";
      cylinders_ += o.str();
    }
  }
  std::string text() const {
    std::string s = header_ + out_.str();
    if (!walls_.empty()) s += "walls:\n" + walls_;
    if (!boxes_.empty()) s += "boxes:\n" + boxes_;
    if (!cylinders_.empty()) s += "cylinders:\n" + cylinders_;
    return s;
  }

 private:
  std::ostringstream out_;
  std::string header_, walls_, boxes_, cylinders_;
};

// The polyline offset by `d` to its left, with mitred joints.
std::vector<Point2> offset_polyline(const std::vector<Point2>& p, double d) {
  std::vector<Point2> out;
  const auto left_normal = [&](std::size_t i) {
    const Point2 t = p[i + 1] - p[i];
    const double n = norm(t);
    return Point2{-t.y / n, t.x / n};
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i == 0) {
      out.push_back(p[0] + d * left_normal(0));
    } else if (i + 1 == p.size()) {
      out.push_back(p[i] + d * left_normal(i - 1));
    } else {
      const Point2 n1 = left_normal(i - 1), n2 = left_normal(i);
      const double c = 1.0 + (n1.x * n2.x + n1.y * n2.y);
      out.push_back(p[i] + (d / c) * (n1 + n2));
    }
  }
  return out;
}

// Distance from `q` to the polyline `p`.
double distance_to_polyline(const std::vector<Point2>& p, Point2 q) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const Point2 a = p[i], ab = p[i + 1] - p[i];
    const double t = std::clamp(((q.x - a.x) * ab.x + (q.y - a.y) * ab.y) / std::max(1e-12, ab.x * ab.x + ab.y * ab.y), 0.0, 1.0);
    best = std::min(best, norm(q - (a + t * ab)));
  }
  return best;
}

// Draws up to `count` obstacles with a test `inside` for their centre and outline reach, at
// least `spacing` apart and `keep` from the start and goal.
std::vector<Placed> scatter(Rng& rng, int count, bool boxes, double size_lo, double size_hi, Bounds2 area,
                            const std::function<bool(Point2, double)>& inside, const std::vector<Point2>& keep_clear,
                            double spacing) {
  std::vector<Placed> placed;
  for (int attempt = 0; attempt < 400 * std::max(1, count) && static_cast<int>(placed.size()) < count; ++attempt) {
    Placed p;
    p.box = boxes;
    p.centre = {uniform(rng, area.min.x, area.max.x), uniform(rng, area.min.y, area.max.y)};
    p.size_x = uniform(rng, size_lo, size_hi);
    p.size_y = uniform(rng, size_lo, size_hi);
    p.yaw = uniform(rng, -M_PI, M_PI);
    p.radius = 0.5 * uniform(rng, size_lo, size_hi);
    p.height = uniform(rng, 0.3, 1.2);
    p.colour = random_colour(rng, 30, 230);
    if (!inside(p.centre, p.reach())) continue;
    bool ok = true;
    for (const Point2& k : keep_clear) ok = ok && norm(p.centre - k) - p.reach() >= 0.9;
    for (const Placed& q : placed) ok = ok && norm(p.centre - q.centre) - p.reach() - q.reach() >= spacing;
    if (ok) placed.push_back(p);
  }
  return placed;
}

// A corridor along `centre` (a polyline from behind the start to past the goal) of width `w`,
// closed behind the start, with clutter along its sides.
ProceduralWorld corridor(Rng& rng, SceneText& scene, WorldFamily family, const std::vector<Point2>& centre, double w,
                         Point2 goal) {
  const double height = uniform(rng, 0.6, 1.6);
  const Rgb left = random_colour(rng, 90, 235);
  const Rgb right = uniform_int(rng, 0, 2) == 0 ? random_colour(rng, 90, 235) : left;
  scene.wall(offset_polyline(centre, 0.5 * w + 0.05), height, left);
  scene.wall(offset_polyline(centre, -0.5 * w - 0.05), height, right);
  scene.wall({offset_polyline(centre, 0.5 * w + 0.05).front(), offset_polyline(centre, -0.5 * w - 0.05).front()},
             height, left);
  ProceduralWorld world;
  world.family = family;
  world.start = {0.0, 0.0, uniform(rng, -0.25, 0.25)};
  world.goal = goal;
  // Clutter against the walls: it narrows the corridor but leaves the middle passable.
  Bounds2 area;
  for (const Point2& q : centre) area = area.united({q, q});
  area = {{area.min.x - w, area.min.y - w}, {area.max.x + w, area.max.y + w}};
  const int count = uniform_int(rng, 0, 4);
  const double half = 0.5 * w;
  const auto against_wall = [&](Point2 c, double reach) {
    const double d = distance_to_polyline(centre, c);
    // Against a wall face, leaving at least 0.75 m of passage beside it.
    return d + reach <= half - 0.02 && d + reach >= half - 0.15 && half + d - reach >= 0.75;
  };
  for (const Placed& p : scatter(rng, count, uniform_int(rng, 0, 2) != 0, 0.2, 0.45, area, against_wall,
                                 {world.start.position(), goal}, 1.0))
    scene.obstacle(p);
  std::ostringstream s;
  s << std::setprecision(3) << to_string(family) << " corridor, width " << w << " m, " << centre.size() - 1
    << " segments, " << count << " clutter obstacles asked";
  world.summary = s.str();
  return world;
}

ProceduralWorld straight(Rng& rng, SceneText& scene) {
  const double w = uniform(rng, 1.0, 2.2), length = uniform(rng, 6.0, 12.0);
  return corridor(rng, scene, WorldFamily::kStraight, {{-1.0, 0.0}, {length + 1.0, 0.0}}, w,
                  {length - 0.5, uniform(rng, -0.2, 0.2) * w});
}

ProceduralWorld l_turn(Rng& rng, SceneText& scene) {
  const double w = uniform(rng, 1.0, 2.2), a = uniform(rng, 3.0, 7.0), b = uniform(rng, 3.0, 6.0);
  const int side = random_sign(rng);
  return corridor(rng, scene, WorldFamily::kLTurn, {{-1.0, 0.0}, {a, 0.0}, {a, side * (b + 1.0)}}, w,
                  {a, side * (b - 0.5)});
}

ProceduralWorld zigzag(Rng& rng, SceneText& scene) {
  const double w = uniform(rng, 1.0, 2.0);
  std::vector<Point2> centre{{-1.0, 0.0}, {uniform(rng, 1.5, 3.0), 0.0}};
  int side = random_sign(rng);
  const int turns = uniform_int(rng, 2, 4);
  for (int i = 0; i < turns; ++i) {
    const double heading = side * uniform(rng, 0.5, 1.0), length = uniform(rng, 1.8, 3.5);
    centre.push_back(centre.back() + length * Point2{std::cos(heading), std::sin(heading)});
    side = -side;
  }
  const Point2 end = centre.back() + uniform(rng, 1.5, 2.5) * Point2{1.0, 0.0};
  centre.push_back(end);
  centre.push_back(end + Point2{1.5, 0.0});
  return corridor(rng, scene, WorldFamily::kZigzag, centre, w, end);
}

ProceduralWorld t_junction(Rng& rng, SceneText& scene) {
  const double w = uniform(rng, 1.0, 2.2), length = uniform(rng, 7.0, 12.0), branch = uniform(rng, 3.0, 5.0);
  const double wb = uniform(rng, 1.0, 2.0), xj = uniform(rng, 2.5, length - 2.5);
  const int side = random_sign(rng);
  const double height = uniform(rng, 0.6, 1.6);
  const Rgb colour = random_colour(rng, 90, 235);
  const double y = 0.5 * w + 0.05, x0 = -1.0, x1 = length + 1.0;
  scene.wall({{x0, -side * y}, {x1, -side * y}}, height, colour);  // the side without the branch
  scene.wall({{x0, side * y}, {xj - 0.5 * wb - 0.05, side * y}, {xj - 0.5 * wb - 0.05, side * (y + branch + 1.0)}},
             height, colour);
  scene.wall({{x1, side * y}, {xj + 0.5 * wb + 0.05, side * y}, {xj + 0.5 * wb + 0.05, side * (y + branch + 1.0)}},
             height, colour);
  scene.wall({{x0, -y}, {x0, y}}, height, colour);
  ProceduralWorld world;
  world.family = WorldFamily::kTJunction;
  world.start = {0.0, 0.0, uniform(rng, -0.25, 0.25)};
  const bool into_branch = uniform_int(rng, 0, 1) == 1;
  world.goal = into_branch ? Point2{xj, side * (y + branch - 0.5)} : Point2{length - 0.5, uniform(rng, -0.2, 0.2) * w};
  std::ostringstream s;
  s << std::setprecision(3) << "t_junction, width " << w << " m, branch " << wb << " m wide at x " << xj << ", goal "
    << (into_branch ? "in the branch" : "straight on");
  world.summary = s.str();
  return world;
}

ProceduralWorld room(Rng& rng, SceneText& scene) {
  const double sx = uniform(rng, 5.0, 8.0), sy = uniform(rng, 4.0, 7.0);
  const Rgb colour = random_colour(rng, 90, 235);
  const double height = uniform(rng, 0.8, 1.6);
  scene.wall({{-0.7, -0.5 * sy}, {sx - 0.7, -0.5 * sy}, {sx - 0.7, 0.5 * sy}, {-0.7, 0.5 * sy}, {-0.7, -0.5 * sy}},
             height, colour);
  ProceduralWorld world;
  world.family = WorldFamily::kRoom;
  world.start = {0.0, uniform(rng, -0.3, 0.3) * sy, uniform(rng, -0.5, 0.5)};
  world.goal = {sx - 1.5, uniform(rng, -0.35, 0.35) * sy};
  const Bounds2 inside{{-0.6, -0.5 * sy + 0.1}, {sx - 0.8, 0.5 * sy - 0.1}};
  const auto in_room = [&](Point2 c, double reach) {
    return c.x - reach > inside.min.x && c.x + reach < inside.max.x && c.y - reach > inside.min.y &&
           c.y + reach < inside.max.y;
  };
  const int boxes = uniform_int(rng, 2, 5), cylinders = uniform_int(rng, 0, 3);
  std::vector<Placed> placed = scatter(rng, boxes, true, 0.3, 0.9, inside, in_room, {world.start.position(), world.goal}, 0.7);
  for (const Placed& p : scatter(rng, cylinders, false, 0.2, 0.6, inside, in_room,
                                 {world.start.position(), world.goal}, 0.7)) {
    bool apart = true;
    for (const Placed& q : placed) apart = apart && norm(p.centre - q.centre) - p.reach() - q.reach() >= 0.7;
    if (apart) placed.push_back(p);
  }
  for (const Placed& p : placed) scene.obstacle(p);
  std::ostringstream s;
  s << std::setprecision(3) << "room " << sx << " x " << sy << " m, " << placed.size() << " furniture obstacles";
  world.summary = s.str();
  return world;
}

ProceduralWorld field(Rng& rng, SceneText& scene, bool boxes) {
  const double length = uniform(rng, 8.0, 12.0), width = uniform(rng, 4.0, 6.0);
  ProceduralWorld world;
  world.family = boxes ? WorldFamily::kBoxField : WorldFamily::kCylinderField;
  world.start = {0.0, 0.0, uniform(rng, -0.3, 0.3)};
  world.goal = {length, uniform(rng, -0.25, 0.25) * width};
  const Bounds2 area{{0.5, -0.5 * width}, {length - 0.3, 0.5 * width}};
  const auto in_area = [&](Point2 c, double) { return area.contains(c); };
  const int count = uniform_int(rng, 5, 12);
  const std::vector<Placed> placed =
      scatter(rng, count, boxes, boxes ? 0.2 : 0.2, boxes ? 0.7 : 0.7, area, in_area,
              {world.start.position(), world.goal}, 0.8);
  for (const Placed& p : placed) scene.obstacle(p);
  std::ostringstream s;
  s << std::setprecision(3) << (boxes ? "box" : "cylinder") << " field " << length << " x " << width << " m, "
    << placed.size() << " obstacles";
  world.summary = s.str();
  return world;
}

}  // namespace

const std::vector<WorldFamily>& all_world_families() {
  static const std::vector<WorldFamily> all{WorldFamily::kStraight, WorldFamily::kLTurn,   WorldFamily::kTJunction,
                                            WorldFamily::kZigzag,   WorldFamily::kRoom,    WorldFamily::kBoxField,
                                            WorldFamily::kCylinderField};
  return all;
}

const char* to_string(WorldFamily family) {
  switch (family) {
    case WorldFamily::kStraight: return "straight";
    case WorldFamily::kLTurn: return "l_turn";
    case WorldFamily::kTJunction: return "t_junction";
    case WorldFamily::kZigzag: return "zigzag";
    case WorldFamily::kRoom: return "room";
    case WorldFamily::kBoxField: return "box_field";
    case WorldFamily::kCylinderField: return "cylinder_field";
  }
  return "straight";
}

std::optional<WorldFamily> world_family_from_name(const std::string& name) {
  for (WorldFamily f : all_world_families())
    if (name == to_string(f)) return f;
  return std::nullopt;
}

ProceduralWorld generate_world(WorldFamily family, std::uint64_t seed) {
  Rng rng(derive_seed(seed, std::string("procedural_world/") + to_string(family)));
  SceneText scene(rng);
  ProceduralWorld world;
  switch (family) {
    case WorldFamily::kStraight: world = straight(rng, scene); break;
    case WorldFamily::kLTurn: world = l_turn(rng, scene); break;
    case WorldFamily::kTJunction: world = t_junction(rng, scene); break;
    case WorldFamily::kZigzag: world = zigzag(rng, scene); break;
    case WorldFamily::kRoom: world = room(rng, scene); break;
    case WorldFamily::kBoxField: world = field(rng, scene, true); break;
    case WorldFamily::kCylinderField: world = field(rng, scene, false); break;
  }
  scene.name(std::string(to_string(family)));
  world.scene_yaml = scene.text();
  return world;
}

}  // namespace saferpath::experiment
