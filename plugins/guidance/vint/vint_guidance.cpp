// `vint` guidance: ViNT (Visual Navigation Transformer) on a topological map, through OpenCV
// DNN. The network interface and the upstream deployment logic are GNM's (waypoint_guidance.h).
#include "saferpath/plugin.h"
#include "waypoint_guidance.h"

namespace saferpath {
namespace {

// ViNT's upstream configuration (train/config/vint.yaml): 85x64 images, context 5, 5 waypoints.
class VintGuidance final : public models::WaypointGuidance {
 public:
  static ParameterSchema schema() { return WaypointGuidance::schema({85, 64, 5, 5}); }
  using WaypointGuidance::WaypointGuidance;
};

}  // namespace
}  // namespace saferpath

SAFERPATH_REGISTER_PLUGIN(saferpath::VintGuidance, "vint",
                          "ViNT visual navigation transformer on a topological map (ONNX via OpenCV DNN)")
