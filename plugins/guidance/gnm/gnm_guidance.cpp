// `gnm` guidance: GNM (General Navigation Model) on a topological map, through OpenCV DNN.
// The network and the upstream deployment logic are shared with `vint` (waypoint_guidance.h).
#include "saferpath/plugin.h"
#include "waypoint_guidance.h"

namespace saferpath {
namespace {

// GNM's upstream configuration (train/config/gnm.yaml): 85x64 images, context 5, 5 waypoints.
class GnmGuidance final : public models::WaypointGuidance {
 public:
  static ParameterSchema schema() { return WaypointGuidance::schema({85, 64, 5, 5}); }
  using WaypointGuidance::WaypointGuidance;
};

}  // namespace
}  // namespace saferpath

SAFERPATH_REGISTER_PLUGIN(saferpath::GnmGuidance, "gnm",
                          "GNM visual navigation model on a topological map (ONNX via OpenCV DNN)")
