// `explore` guidance: goal-free smooth forward arcs whose curvature wanders in time
// (Ornstein–Uhlenbeck, seeded), blind to obstacles — the role of NoMaD with its goal masked.
// A surrogate for a learned exploration policy; see docs/algorithms.md.
#include <cmath>
#include <optional>
#include <random>
#include <sstream>

#include "saferpath/ornstein_uhlenbeck.h"
#include "saferpath/guidance_source.h"
#include "saferpath/plugin.h"
#include "saferpath/random.h"

namespace saferpath {
namespace {

class ExploreGuidance final : public GuidanceSource {
 public:
  static ParameterSchema schema() {
    ParameterSchema s;
    s.add_int("waypoints", 8, "K: waypoints emitted ahead of the robot each frame").range(1, 1000);
    s.add_double("spacing", 0.25, "Straight-line distance between consecutive waypoints").unit("m").greater_than(0);
    s.add_double("nominal_speed", 0.0, "dt = spacing / nominal_speed (0 = the robot's max linear velocity)").unit("m/s").at_least(0);
    s.add_double("max_curvature", 1.0, "Bound on the arcs' curvature (spacing * max_curvature must be < 2)").unit("1/m").greater_than(0);
    s.add_double("curvature_std", 0.5, "Stationary std of the latent curvature process (before the bound)").unit("1/m").at_least(0);
    s.add_double("correlation_time", 2.0, "Correlation time of the curvature").unit("s").greater_than(0);
    s.add_double("frame_period", 0.1, "Time step of the curvature process when observation times do not advance").unit("s").greater_than(0);
    s.add_check([](const Parameters& p) {
      if (p.get_double("spacing") * p.get_double("max_curvature") >= 2.0)
        p.fail("max_curvature", "spacing * max_curvature < 2 (a chord cannot exceed the diameter)");
    });
    return s;
  }

  ExploreGuidance(const Parameters& p, const PluginContext& ctx)
      : seed_(ctx.seed),
        waypoints_(static_cast<std::size_t>(p.get_int("waypoints"))),
        spacing_(p.get_double("spacing")),
        max_curvature_(p.get_double("max_curvature")),
        frame_period_(p.get_double("frame_period")),
        latent_(p.get_double("curvature_std"), p.get_double("correlation_time")) {
    const double speed = p.get_double("nominal_speed") > 0.0 ? p.get_double("nominal_speed") : ctx.robot->max_linear_velocity;
    dt_ = spacing_ / speed;
    reset();
  }

  void reset() override {
    latent_.reset();
    last_time_.reset();
    rng_.seed(derive_seed(seed_, "explore/curvature"));
  }

  Guidance propose(const Observation& observation) override {
    double step = frame_period_;
    if (last_time_ && std::isfinite(observation.time) && observation.time > *last_time_) step = observation.time - *last_time_;
    if (std::isfinite(observation.time)) last_time_ = observation.time;
    // The latent process is squashed into (-max, max): near-linear for small values, bounded.
    const double kappa = max_curvature_ * std::tanh(latent_.step(step, rng_) / max_curvature_);

    // Points on the circle of curvature kappa tangent to the robot's x axis at the origin,
    // consecutive ones a chord of exactly `spacing` apart (central angle phi per step).
    const double phi = 2.0 * std::asin(0.5 * spacing_ * std::abs(kappa)) * (kappa < 0.0 ? -1.0 : 1.0);
    std::vector<Point2> points{{0.0, 0.0}};
    for (std::size_t k = 1; k <= waypoints_; ++k) {
      const double a = phi * static_cast<double>(k);
      if (std::abs(kappa) < 1e-9) {
        points.push_back({spacing_ * static_cast<double>(k), 0.0});
      } else {
        points.push_back({std::sin(a) / kappa, (1.0 - std::cos(a)) / kappa});
      }
    }
    Guidance g;
    g.trajectory = Trajectory::from_points(points, dt_, Frame::kRobot, observation.state.pose);
    std::ostringstream m;
    m << "curvature " << kappa << " 1/m";
    g.message = m.str();
    return g;
  }

 private:
  std::uint64_t seed_;
  std::size_t waypoints_;
  double spacing_;
  double max_curvature_;
  double frame_period_;
  double dt_ = 1.0;
  OrnsteinUhlenbeck latent_;
  std::mt19937_64 rng_;
  std::optional<double> last_time_;
};

}  // namespace
}  // namespace saferpath

SAFERPATH_REGISTER_PLUGIN(saferpath::ExploreGuidance, "explore",
                          "Goal-free smooth forward arcs with temporally correlated curvature, blind to obstacles (surrogate guidance)")
