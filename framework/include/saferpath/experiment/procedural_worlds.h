#pragma once
// Procedurally generated worlds for training data: corridors (straight, L, T, zig-zag), rooms
// and open fields of boxes or cylinders, with drawn sizes, colours and floor textures.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "saferpath/geometry.h"

namespace saferpath::experiment {

// The kinds of world generate_world() makes.
enum class WorldFamily { kStraight, kLTurn, kTJunction, kZigzag, kRoom, kBoxField, kCylinderField };

// Every family, in enum order.
const std::vector<WorldFamily>& all_world_families();

// "straight", "l_turn", "t_junction", "zigzag", "room", "box_field", "cylinder_field".
const char* to_string(WorldFamily family);

// The family named `name` (to_string()), or nullopt.
std::optional<WorldFamily> world_family_from_name(const std::string& name);

// One generated world: a scene file (the simulator's world schema, every obstacle on the prior
// layer: nothing is hidden from the expert), and a task in it.
struct ProceduralWorld {
  WorldFamily family = WorldFamily::kStraight;
  std::string scene_yaml;  // a complete scene document (docs/simulator.md)
  Pose2 start;             // world frame
  Point2 goal;             // world frame; a collision-free route from start exists unless obstacles block it
  std::string summary;     // the drawn geometry in words (for the manifest)
};

// Draws a world of `family` from `seed` (equal seeds give equal worlds). The corridors are
// 1.0-2.2 m wide and 6-14 m long; rooms 5-8 m; fields 8-12 m long. Obstacles keep 0.9 m from
// the start and the goal; whether a route exists between them is for the caller to check.
ProceduralWorld generate_world(WorldFamily family, std::uint64_t seed);

}  // namespace saferpath::experiment
