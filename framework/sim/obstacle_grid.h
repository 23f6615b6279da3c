#pragma once
// Internal: a uniform 2-D grid over the obstacles' outlines, for nearest-obstacle searches
// and ray traversal. Immutable after build; thread-safe to read.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "prism_intersection.h"
#include "saferpath/sim/obstacle.h"
#include "saferpath/sim/world.h"

namespace saferpath::sim::detail {

struct ObstacleGrid {
  Bounds2 box;         // union of all outlines (padded to a positive size)
  double cell = 1.0;   // metres, cell edge
  int nx = 0, ny = 0;  // 0 when there are no obstacles
  double max_height = 0.0;
  std::vector<std::uint32_t> offsets;  // CSR: cell k holds items[offsets[k] .. offsets[k+1])
  std::vector<std::uint32_t> items;    // obstacle indices
  std::vector<Prism> prisms;           // one per obstacle, same order
  std::vector<Layer> layers;           // one per obstacle, same order

  // A grid of about one obstacle per cell (at most 2^16 cells) over `obstacles`.
  static ObstacleGrid build(const std::vector<Obstacle>& obstacles);

  bool empty() const { return nx == 0; }
  // The cell column / row holding x / y, clamped to the grid (clamping before the integer
  // conversion keeps far-away and non-finite coordinates well defined).
  int column(double x) const { return index((x - box.min.x) / cell, nx); }
  int row(double y) const { return index((y - box.min.y) / cell, ny); }
  static int index(double cells, int count) {
    if (!(cells >= 0.0)) return 0;  // also NaN
    return cells >= count - 1 ? count - 1 : static_cast<int>(cells);
  }
  const std::uint32_t* cell_begin(int ix, int iy) const { return items.data() + offsets[iy * nx + ix]; }
  const std::uint32_t* cell_end(int ix, int iy) const { return items.data() + offsets[iy * nx + ix + 1]; }

  // The obstacle of `layers` minimising distance(index) — the signed distance from a query
  // shape centred at `centre` to obstacles[index], at least (distance from centre) - extent —
  // searching rings of cells outward until no farther cell can hold a nearer one.
  template <class Distance>
  Nearest nearest(Point2 centre, double extent, LayerSet layers, const std::vector<Obstacle>& obstacles,
                  Distance&& distance) const {
    Nearest best{std::numeric_limits<double>::infinity(), -1};
    if (empty()) return best;
    const int ci = column(centre.x), cj = row(centre.y);
    const int rings = std::max(nx, ny);
    auto visit = [&](int ix, int iy) {
      if (ix < 0 || iy < 0 || ix >= nx || iy >= ny) return;
      for (const std::uint32_t* it = cell_begin(ix, iy); it != cell_end(ix, iy); ++it) {
        if (!layers.contains(obstacles[*it].layer)) continue;
        const double d = distance(*it);
        if (d < best.distance) best = {d, static_cast<int>(*it)};
      }
    };
    for (int r = 0; r <= rings; ++r) {
      // Every cell of ring r is at least (r - 1) cells away from the centre's (clamped) cell.
      if (r >= 1 && (r - 1) * cell - extent > best.distance) break;
      for (int j = cj - r; j <= cj + r; ++j) {
        if (j < 0 || j >= ny) continue;
        if (j == cj - r || j == cj + r) {
          for (int i = ci - r; i <= ci + r; ++i) visit(i, j);
        } else {
          visit(ci - r, j);
          if (r > 0) visit(ci + r, j);
        }
      }
    }
    return best;
  }
};

}  // namespace saferpath::sim::detail
