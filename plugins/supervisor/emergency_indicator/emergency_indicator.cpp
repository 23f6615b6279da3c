// `emergency_indicator` supervisor: the paper's Emergency Indicator.
//
// While refinements are feasible it tracks them. When one is not (or its trajectory is empty
// or non-finite), it stops (v = 0) and rotates in place at `rotation_rate` toward the side
// with more free space in a near-field region of the current score field, holding that
// direction. When a feasible refinement appears it stops turning and holds the heading while the
// following frames confirm it; it releases only after `release_after` consecutive feasible
// refinements — each computed on a fresh frame; nothing from before the rotation is ever
// re-used (the official controller re-queues the pre-rotation data). An infeasible frame while
// confirming resumes the rotation in the same direction. With `sweep_limit` below pi (beyond the
// paper) it first searches the headings near the one it started from: having turned sweep_limit
// toward the freer side without a release, it turns back through the start heading to
// sweep_limit on the other side, and only then keeps turning (the paper's rule). After
// `max_rotation` radians of measured rotation (the sweep's included) without release it reports
// "stuck" and stops (or keeps turning, see stop_when_stuck).
#include <cmath>
#include <sstream>

#include "free_space_side.h"
#include "saferpath/plugin.h"
#include "saferpath/tube.h"
#include "saferpath/safety_supervisor.h"

namespace saferpath::supervisor {
namespace {

class EmergencyIndicator final : public SafetySupervisor {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_double("rotation_rate", M_PI / 4, "Yaw rate of the emergency rotation (official: 45 deg in 1 s)")
        .unit("rad/s")
        .greater_than(0);
    s.add_int("release_after", 1, "Consecutive feasible refinements needed to stop rotating (1: track the first, as the official code re-plans after its rotation)").at_least(1);
    s.add_double("max_rotation", 2 * M_PI, "Measured rotation after which the robot is reported stuck").unit("rad").greater_than(0);
    s.add_bool("stop_when_stuck", true, "Stuck: stop (true) or keep rotating (false)");
    s.add_double("sweep_limit", M_PI,
                 "Beyond the paper: search headings within this angle of the start heading on both sides (the freer "
                 "side first) before turning further; pi (default): the paper's rule, no sweep")
        .unit("rad")
        .greater_than(0)
        .at_most(M_PI);
    s.add_enum("tie_break", "clockwise", {"clockwise", "counterclockwise"},
               "Direction when both sides are equally free (official: clockwise)");
    s.add_double("region_x_min", 0.3, "Near field: start ahead of the robot").unit("m").at_least(0);
    s.add_double("region_x_max", 1.5, "Near field: end ahead of the robot").unit("m").greater_than(0);
    s.add_double("region_half_width", 1.0, "Near field: extent to each side").unit("m").greater_than(0);
    s.add_double("region_resolution", 0.05, "Near field: grid spacing").unit("m").greater_than(0);
    s.add_double("free_below", kObstacleBoundary,
                 "A near-field point counts as free (for the rotation direction) when its score is below this "
                 "(default: the obstacle boundary 0)")
        .range(-1, 1);
    s.add_check([](const Parameters& p) {
      if (!(p.get_double("region_x_min") < p.get_double("region_x_max")))
        p.fail("region_x_max", "must be greater than region_x_min");
    });
    return s;
  }

  EmergencyIndicator(const Parameters& p, const PluginContext& context)
      : rate_(p.get_double("rotation_rate")),
        release_after_(static_cast<int>(p.get_int("release_after"))),
        max_rotation_(p.get_double("max_rotation")),
        stop_when_stuck_(p.get_bool("stop_when_stuck")),
        sweep_limit_(p.get_double("sweep_limit")),
        tie_clockwise_(p.get_enum("tie_break") == "clockwise"),
        logger_(context.logger) {
    region_.x_min = p.get_double("region_x_min");
    region_.x_max = p.get_double("region_x_max");
    region_.half_width = p.get_double("region_half_width");
    region_.resolution = p.get_double("region_resolution");
    region_.free_below = p.get_double("free_below");
  }

  void reset() override { rotating_ = false; }

  Decision decide(const SupervisionRequest& request) override {
    const Refinement& r = request.refinement;
    const bool finite = !r.trajectory.empty() && r.trajectory.is_finite();
    const bool claim_holds = !r.unchecked_claim || (finite && verify_feasibility(r.trajectory, request.field, *r.unchecked_claim).safe);
    const bool usable = r.feasible && finite && claim_holds;
    if (!rotating_) {
      if (usable) return Decision::track(r.trajectory, "refinement feasible");
      const char* cause = !r.feasible ? "refinement infeasible"
                          : !finite   ? "refinement unusable"
                                      : "refinement failed the supervisor's tube check (the refiner did not verify it)";
      return start_rotation(request, cause);
    }
    const double turned = wrap_angle(request.state.pose.theta - last_heading_);
    rotated_ += std::abs(turned);
    offset_ += turned;
    last_heading_ = request.state.pose.theta;
    streak_ = usable ? streak_ + 1 : 0;
    if (streak_ >= release_after_) {
      rotating_ = false;
      logger_.info("released after ", rotated_, " rad of rotation");
      return Decision::track(r.trajectory, "released: " + std::to_string(streak_) + " feasible refinements in a row");
    }
    std::ostringstream why;
    if (streak_ > 0) {
      // A safe trajectory appeared: hold this heading (v = 0, omega = 0) while the next frames
      // confirm it, instead of turning past it.
      why << "confirming a safe trajectory (" << streak_ << "/" << release_after_ << " feasible)";
      Decision d = Decision::stop(why.str());
      d.emergency = true;
      return d;
    }
    if (rotated_ >= max_rotation_) {
      why << "stuck: rotated " << rotated_ << " rad without a safe trajectory";
      if (stop_when_stuck_) {
        Decision d = Decision::stop(why.str());
        d.emergency = true;
        return d;
      }
    } else {
      // The sweep: at the limit on the first side, turn back toward the other; at the limit on
      // the other side, go on turning that way.
      if (sweep_limit_ < M_PI && sweeps_ < 2 && omega_ * offset_ >= rate_ * sweep_limit_) {
        ++sweeps_;
        if (sweeps_ == 1) omega_ = -omega_;
        logger_.info("emergency sweep: ", sweeps_ == 1 ? "turning back through the start heading" : "turning on",
                     " at ", offset_, " rad from it");
      }
      why << "emergency rotation " << (omega_ > 0 ? "left" : "right") << " (" << rotated_ << " rad so far, "
          << streak_ << "/" << release_after_ << " feasible)";
    }
    return Decision::rotate(omega_, why.str());
  }

 private:
  Decision start_rotation(const SupervisionRequest& request, const std::string& cause) {
    const FreeSpaceCount c = count_free_space(request.field, region_);
    const bool left = c.left > c.right || (c.left == c.right && !tie_clockwise_);
    omega_ = left ? rate_ : -rate_;
    rotating_ = true;
    rotated_ = 0.0;
    offset_ = 0.0;
    sweeps_ = 0;
    streak_ = 0;
    last_heading_ = request.state.pose.theta;
    std::ostringstream why;
    why << cause << ": rotating " << (left ? "left" : "right") << " (free near-field points left " << c.left
        << ", right " << c.right << ")";
    logger_.info(why.str());
    return Decision::rotate(omega_, why.str());
  }

  double rate_;
  int release_after_;
  double max_rotation_;
  bool stop_when_stuck_;
  double sweep_limit_;
  bool tie_clockwise_;
  NearField region_;
  Logger logger_;
  bool rotating_ = false;
  double omega_ = 0.0;
  double rotated_ = 0.0;      // measured rotation since the start, |each step| summed
  double offset_ = 0.0;       // signed heading change since the start (left positive)
  int sweeps_ = 0;            // sweep limits reached: 0, 1 (turned back), 2 (turning on)
  double last_heading_ = 0.0;
  int streak_ = 0;
};

}  // namespace
}  // namespace saferpath::supervisor

SAFERPATH_REGISTER_PLUGIN(saferpath::supervisor::EmergencyIndicator, "emergency_indicator",
                          "Stops and rotates toward free space when no safe trajectory exists (paper's Emergency Indicator)")
