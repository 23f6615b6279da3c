#pragma once
// The obstacles of a simulated world: extruded 2-D shapes standing on the floor (z = 0).
// Conventions (docs/simulator.md): world frame = the odom frame of the simulated robot,
// metres, radians CCW; colours are 8-bit RGB.

#include <cstdint>
#include <string>

#include "saferpath/geometry.h"

namespace saferpath::sim {

// Which part of the world an obstacle belongs to: `kPrior` obstacles were known when the
// guidance was made; `kUnseen` obstacles were added at deployment.
enum class Layer { kPrior, kUnseen };

// "prior" or "unseen".
const char* to_string(Layer layer);

// A set of layers for queries (clearance, collision, ray casts). A value type; thread-safe.
class LayerSet {
 public:
  // The empty set; add layers with with().
  constexpr LayerSet() = default;
  static constexpr LayerSet all() { return LayerSet(3u); }
  static constexpr LayerSet only(Layer layer) { return LayerSet(bit(layer)); }
  constexpr LayerSet with(Layer layer) const { return LayerSet(bits_ | bit(layer)); }
  constexpr bool contains(Layer layer) const { return (bits_ & bit(layer)) != 0u; }
  constexpr bool empty() const { return bits_ == 0u; }

 private:
  constexpr explicit LayerSet(unsigned bits) : bits_(bits) {}
  static constexpr unsigned bit(Layer layer) { return layer == Layer::kPrior ? 1u : 2u; }
  unsigned bits_ = 0u;
};

// An 8-bit RGB colour.
struct Colour {
  std::uint8_t r = 128, g = 128, b = 128;
};

// One obstacle: a box (rectangle of any yaw) or a cylinder (disc), extruded from the floor
// (z = 0) up to `height`. A plain value; thread-safe to share read-only.
struct Obstacle {
  enum class Shape { kBox, kCylinder };
  Shape shape = Shape::kBox;
  Point2 centre;        // metres, world frame
  double yaw = 0.0;     // radians, box only: rotation of the box's x axis from world x
  double half_x = 0.5;  // metres, box only: half size along the box's x axis, > 0
  double half_y = 0.5;  // metres, box only: half size along the box's y axis, > 0
  double radius = 0.5;  // metres, cylinder only, > 0
  double height = 1.0;  // metres above the floor, > 0
  Colour colour;
  Layer layer = Layer::kPrior;
  std::string source;  // where it came from, for messages: "boxes[2]", "randomisers[0]#5"

  // A box of full sizes size_x × size_y (metres) rotated by yaw (radians) about `centre`.
  static Obstacle box(Point2 centre, double size_x, double size_y, double yaw, double height, Colour colour,
                      Layer layer);
  // A cylinder of `radius` about `centre`.
  static Obstacle cylinder(Point2 centre, double radius, double height, Colour colour, Layer layer);

  // 2-D signed distance (metres) from `p` to the outline: > 0 outside, < 0 inside (exact).
  double signed_distance(Point2 p) const;

  // The axis-aligned rectangle containing the 2-D outline.
  Bounds2 bounds() const;
};

// 2-D signed distance (metres) between the outlines of two obstacles (heights ignored):
// the exact gap when they are apart, minus the penetration depth (along the best separating
// axis) when they overlap, 0 when they touch. Symmetric.
double outline_distance(const Obstacle& a, const Obstacle& b);

}  // namespace saferpath::sim
