#include "saferpath/sim/randomiser.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace saferpath::sim {
namespace {

// A uniform draw in [lo, hi] from the generator's top 53 bits: identical on every platform,
// unlike std::uniform_real_distribution.
double uniform(std::mt19937_64& rng, double lo, double hi) {
  const double unit = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * unit;
}

void check_range(double lo, double hi, bool positive, const char* what) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo <= hi))
    throw std::invalid_argument(std::string("randomiser: ") + what + " range must be finite with lo <= hi");
  if (positive && !(lo > 0.0)) throw std::invalid_argument(std::string("randomiser: ") + what + " must be > 0");
}

void check_spec(const RandomiserSpec& s) {
  if (s.count < 0) throw std::invalid_argument("randomiser: count must be >= 0");
  if (s.max_attempts < 1) throw std::invalid_argument("randomiser: max_attempts must be >= 1");
  if (s.region.empty() || !is_finite(s.region.min) || !is_finite(s.region.max))
    throw std::invalid_argument("randomiser: region must be finite with min <= max");
  if (!(std::isfinite(s.min_spacing) && s.min_spacing >= 0.0))
    throw std::invalid_argument("randomiser: min_spacing must be finite and >= 0");
  check_range(s.height_lo, s.height_hi, true, "height");
  if (s.shape == Obstacle::Shape::kBox) {
    check_range(s.size_x_lo, s.size_x_hi, true, "size_x");
    check_range(s.size_y_lo, s.size_y_hi, true, "size_y");
    check_range(s.yaw_lo, s.yaw_hi, false, "yaw");
  } else {
    check_range(s.radius_lo, s.radius_hi, true, "radius");
  }
  for (const KeepClear& k : s.keep_clear)
    if (!is_finite(k.centre) || !(std::isfinite(k.radius) && k.radius >= 0.0))
      throw std::invalid_argument("randomiser: keep-clear discs need a finite centre and radius >= 0");
}

}  // namespace

std::vector<Obstacle> draw_obstacles(const RandomiserSpec& spec, std::uint64_t seed, const std::vector<Obstacle>& avoid,
                                     const std::string& source) {
  check_spec(spec);
  std::mt19937_64 rng(seed);
  std::vector<Obstacle> placed;
  placed.reserve(static_cast<std::size_t>(spec.count));
  auto clear_of = [&](const Obstacle& o, const std::vector<Obstacle>& others) {
    for (const Obstacle& other : others)
      if (outline_distance(o, other) < spec.min_spacing) return false;
    return true;
  };
  for (int k = 0; k < spec.count; ++k) {
    bool ok = false;
    for (int attempt = 0; attempt < spec.max_attempts && !ok; ++attempt) {
      // Draw the shape first, then a centre that keeps the whole outline inside the region.
      Obstacle o;
      const double height = uniform(rng, spec.height_lo, spec.height_hi);
      if (spec.shape == Obstacle::Shape::kBox) {
        const double sx = uniform(rng, spec.size_x_lo, spec.size_x_hi);
        const double sy = uniform(rng, spec.size_y_lo, spec.size_y_hi);
        const double yaw = uniform(rng, spec.yaw_lo, spec.yaw_hi);
        o = Obstacle::box({0.0, 0.0}, sx, sy, yaw, height, spec.colour, spec.layer);
      } else {
        o = Obstacle::cylinder({0.0, 0.0}, uniform(rng, spec.radius_lo, spec.radius_hi), height, spec.colour,
                               spec.layer);
      }
      const Bounds2 extent = o.bounds();  // about the origin
      const double x_lo = spec.region.min.x - extent.min.x, x_hi = spec.region.max.x - extent.max.x;
      const double y_lo = spec.region.min.y - extent.min.y, y_hi = spec.region.max.y - extent.max.y;
      const double ux = uniform(rng, 0.0, 1.0), uy = uniform(rng, 0.0, 1.0);  // always drawn: stable streams
      if (x_lo > x_hi || y_lo > y_hi) continue;                               // this size does not fit the region
      o.centre = {x_lo + (x_hi - x_lo) * ux, y_lo + (y_hi - y_lo) * uy};
      bool keeps_clear = true;
      for (const KeepClear& disc : spec.keep_clear)
        if (o.signed_distance(disc.centre) < disc.radius) keeps_clear = false;
      if (!keeps_clear || !clear_of(o, avoid) || !clear_of(o, placed)) continue;
      o.source = source + "#" + std::to_string(k);
      placed.push_back(o);
      ok = true;
    }
    if (!ok)
      throw std::runtime_error("could place only " + std::to_string(k) + " of " + std::to_string(spec.count) +
                               " obstacles within " + std::to_string(spec.max_attempts) +
                               " draws each (region too small, spacing or keep-clear too large)");
  }
  return placed;
}

}  // namespace saferpath::sim
