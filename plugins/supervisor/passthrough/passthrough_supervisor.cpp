// `passthrough` supervisor: always tracks the refined trajectory, even when it is infeasible
// (then it is the guidance unchanged) — the "w/o Em" ablation of the paper.
#include "saferpath/plugin.h"
#include "saferpath/safety_supervisor.h"

namespace saferpath {
namespace {

class PassthroughSupervisor final : public SafetySupervisor {
 public:
  static ParameterSchema schema() { return {}; }
  PassthroughSupervisor(const Parameters&, const PluginContext&) {}

  Decision decide(const SupervisionRequest& request) override {
    return Decision::track(request.refinement.trajectory,
                           request.refinement.feasible ? "refinement feasible" : "refinement infeasible, tracked anyway");
  }
};

}  // namespace
}  // namespace saferpath

SAFERPATH_REGISTER_PLUGIN(saferpath::PassthroughSupervisor, "passthrough",
                          "Always tracks the refinement (no emergency behaviour)")
