// `pd` tracker: the upstream visual-navigation PD controller (visualnav-transformer
// pd_controller.py), used by the baselines.
//
// Each tick it expresses the reference in the current robot frame, takes the pose
// `lookahead` steps past the reference pose nearest the robot, and commands
//   v = dx / dt,  omega = atan(dy / dx) / dt
// (dx ~ 0: v = 0, omega = sign(dy) * pi / (2 dt); dx and dy ~ 0: omega = heading / dt),
// clipped to v in [0, max_v] and |omega| <= max_w.
//
// Deviation from upstream, on purpose: upstream applies the waypoint of the last frame as it
// was at capture; here the reference is re-expressed in the robot frame of every control tick
// so that a tracker running faster than the camera does not overshoot. Upstream's waypoint
// index 2 (third predicted waypoint, no origin row) is lookahead 3 here, because our
// trajectories start at the robot.
#include <algorithm>
#include <cmath>
#include <limits>

#include "saferpath/plugin.h"
#include "saferpath/tracker.h"

namespace saferpath {
namespace {

class PdTracker final : public Tracker {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_int("lookahead", 3, "Poses past the nearest reference pose to steer at").at_least(1);
    s.add_double("dt", 0.25, "Time constant (upstream: 1 / frame_rate)").unit("s").greater_than(0);
    s.add_double("max_v", 0.2, "Largest forward speed (upstream max_v)").unit("m/s").greater_than(0);
    s.add_double("max_w", 0.4, "Largest yaw rate magnitude (upstream max_w)").unit("rad/s").greater_than(0);
    s.add_double("epsilon", 1e-8, "Below this |dx| (and |dy|) the special cases apply").unit("m").greater_than(0);
    return s;
  }

  PdTracker(const Parameters& p, const PluginContext&)
      : lookahead_(static_cast<std::size_t>(p.get_int("lookahead"))),
        dt_(p.get_double("dt")),
        max_v_(p.get_double("max_v")),
        max_w_(p.get_double("max_w")),
        eps_(p.get_double("epsilon")) {}

  TrackerOutput track(const Trajectory& reference, const RobotState& state) override {
    TrackerOutput out;
    const Trajectory local = reference.to_robot(state.pose);
    if (local.empty()) return {Command::stop(), {}, false, "empty reference"};
    std::size_t nearest = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < local.size(); ++i) {
      const double d = std::hypot(local.poses[i].x, local.poses[i].y);
      if (d < best) {
        best = d;
        nearest = i;
      }
    }
    const Pose2& target = local.poses[std::min(nearest + lookahead_, local.size() - 1)];
    const double dx = target.x, dy = target.y;
    double v = 0.0, w = 0.0;
    if (std::abs(dx) < eps_ && std::abs(dy) < eps_) {
      w = target.theta / dt_;
    } else if (std::abs(dx) < eps_) {
      w = (dy > 0 ? 1.0 : -1.0) * M_PI / (2.0 * dt_);
    } else {
      v = dx / dt_;
      w = std::atan(dy / dx) / dt_;
    }
    out.command = {std::clamp(v, 0.0, max_v_), std::clamp(w, -max_w_, max_w_)};
    out.status = "ok";
    return out;
  }

 private:
  std::size_t lookahead_;
  double dt_, max_v_, max_w_, eps_;
};

}  // namespace
}  // namespace saferpath

SAFERPATH_REGISTER_PLUGIN(saferpath::PdTracker, "pd", "The upstream visual-navigation PD controller (baselines)")
