#pragma once
// A simulated world as the PriorMap a guidance source plans on.

#include "saferpath/mission.h"
#include "saferpath/sim/world.h"

namespace saferpath::sim {

// The obstacles of `layers` of a world (by default only the prior layer: what the guidance
// knew before the unseen obstacles were added). Immutable; thread-safe.
class WorldPriorMap final : public PriorMap {
 public:
  explicit WorldPriorMap(World world, LayerSet layers = LayerSet::only(Layer::kPrior), double margin = 1.0)
      : world_(std::move(world)), layers_(layers), margin_(margin) {}
  double clearance(Point2 point) const override { return world_.clearance(point, layers_); }
  // The obstacles' bounding box grown by `margin` metres on every side (empty if none).
  Bounds2 bounds() const override {
    Bounds2 b = world_.bounds(layers_);
    if (b.empty()) return b;
    return {{b.min.x - margin_, b.min.y - margin_}, {b.max.x + margin_, b.max.y + margin_}};
  }

 private:
  World world_;
  LayerSet layers_;
  double margin_;
};

}  // namespace saferpath::sim
