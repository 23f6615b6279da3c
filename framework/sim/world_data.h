#pragma once
// Internal: the shared, immutable contents of a World.

#include <vector>

#include "obstacle_grid.h"
#include "saferpath/sim/world.h"

namespace saferpath::sim {

struct World::Data {
  Floor floor;
  Colour sky{170, 200, 235};
  std::vector<Obstacle> obstacles;
  detail::ObstacleGrid grid;
};

}  // namespace saferpath::sim
