#include "obstacle_grid.h"

namespace saferpath::sim::detail {

ObstacleGrid ObstacleGrid::build(const std::vector<Obstacle>& obstacles) {
  ObstacleGrid g;
  if (obstacles.empty()) return g;
  for (const Obstacle& o : obstacles) {
    g.prisms.push_back(Prism::of(o));
    g.layers.push_back(o.layer);
    g.box = g.box.united(o.bounds());
    g.max_height = std::max(g.max_height, o.height);
  }
  const double pad = 1e-6;
  g.box.min = g.box.min - Point2{pad, pad};
  g.box.max = g.box.max + Point2{pad, pad};
  const double w = g.box.max.x - g.box.min.x, h = g.box.max.y - g.box.min.y;
  constexpr double kMaxCells = 65536.0;
  g.cell = 0.5 * std::sqrt(w * h / static_cast<double>(obstacles.size()));  // ~4 cells per obstacle
  g.cell = std::max({g.cell, std::sqrt(w * h / kMaxCells), w / 4096.0, h / 4096.0});
  g.nx = std::max(1, static_cast<int>(std::ceil(w / g.cell)));
  g.ny = std::max(1, static_cast<int>(std::ceil(h / g.cell)));

  // Two passes: count the outlines touching each cell (by their bounds), then fill.
  std::vector<std::uint32_t> counts(static_cast<std::size_t>(g.nx) * g.ny + 1, 0);
  auto for_cells = [&](const Obstacle& o, auto&& f) {
    const Bounds2 b = o.bounds();
    for (int iy = g.row(b.min.y); iy <= g.row(b.max.y); ++iy)
      for (int ix = g.column(b.min.x); ix <= g.column(b.max.x); ++ix) f(iy * g.nx + ix);
  };
  for (const Obstacle& o : obstacles) for_cells(o, [&](int k) { ++counts[k + 1]; });
  g.offsets.assign(counts.size(), 0);
  for (std::size_t k = 1; k < counts.size(); ++k) g.offsets[k] = g.offsets[k - 1] + counts[k];
  g.items.resize(g.offsets.back());
  std::vector<std::uint32_t> fill(g.offsets.begin(), g.offsets.end() - 1);
  for (std::uint32_t i = 0; i < obstacles.size(); ++i) for_cells(obstacles[i], [&](int k) { g.items[fill[k]++] = i; });
  return g;
}

}  // namespace saferpath::sim::detail
