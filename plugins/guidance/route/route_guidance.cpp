// `route` guidance: plans once per episode on the mission's prior map with OMPL (RRT* or RRT#
// in R², clearance-aware), then each frame emits K waypoints ahead along that route in the
// robot frame at capture — the paper's guidance "generated in the original environment". A
// surrogate for a learned guidance model; see docs/algorithms.md for the imperfections.
#include <cmath>
#include <deque>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

#include "saferpath/ornstein_uhlenbeck.h"
#include "imperfection_episodes.h"
#include "route_follower.h"
#include "plan_cache.h"
#include "route_parameters.h"
#include "route_planner.h"
#include "saferpath/guidance_source.h"
#include "saferpath/plugin.h"
#include "saferpath/random.h"

namespace saferpath {
namespace {

class RouteGuidance final : public GuidanceSource {
 public:
  static ParameterSchema schema() {
    ParameterSchema s = route::planner_parameters().schema();
    s.add_int("waypoints", 8, "K: waypoints emitted ahead of the robot each frame").range(1, 1000);
    s.add_double("spacing", 0.25, "Straight-line distance between consecutive waypoints").unit("m").greater_than(0);
    s.add_double("nominal_speed", 0.0, "dt = spacing / nominal_speed (0 = the robot's max linear velocity)").unit("m/s").at_least(0);
    s.add_double("search_window", 2.0, "Progress search window ahead of the current progress").unit("m").greater_than(0);
    s.add_double("frame_period", 0.1, "Time step of the noise processes when observation times do not advance").unit("s").greater_than(0);
    s.add_double("lateral_noise", 0.0, "Imperfection: stationary std of a lateral offset of the waypoints (Ornstein-Uhlenbeck)").unit("m").at_least(0);
    s.add_double("noise_correlation_time", 1.0, "Correlation time of the lateral offset").unit("s").greater_than(0);
    s.add_double("heading_bias", 0.0, "Imperfection: rotation of the emitted waypoints about the robot (CCW)").unit("rad").range(-1, 1);
    s.add_double("drop_probability", 0.0, "Imperfection: probability that a frame gives no guidance").range(0, 1);
    s.add_double("detour_rate", 0.0, "Imperfection (training data): detours started per second of driving (Poisson); a detour shifts the waypoints sideways, then ends and the robot recovers").unit("1/s").range(0, 10);
    s.add_double("detour_duration", 1.5, "How long one detour lasts").unit("s").range(0.01, 60);
    s.add_double("detour_offset", 0.3, "Largest lateral shift of a detour; each draws |shift| in [offset/2, offset] and a random side").unit("m").range(0, 5);
    s.add_double("spin_rate", 0.0, "Imperfection (training data): turns away started per second of driving (Poisson); a turn rotates the waypoints about the robot, so it turns away from the route, then ends and the robot turns back").unit("1/s").range(0, 10);
    s.add_double("spin_duration", 2.0, "How long one turn away lasts").unit("s").range(0.01, 60);
    s.add_double("spin_angle", 3.14159, "Largest rotation of a turn away; each draws |angle| in [angle/2, angle] and a random side").unit("rad").range(0, 3.14159);
    s.add_double("latency", 0.0, "Imperfection: waypoints computed from the pose this long before capture").unit("s").at_least(0);
    return s;
  }

  RouteGuidance(const Parameters& p, const PluginContext& ctx)
      : logger_(ctx.logger),
        seed_(ctx.seed),
        waypoints_(static_cast<std::size_t>(p.get_int("waypoints"))),
        spacing_(p.get_double("spacing")),
        search_window_(p.get_double("search_window")),
        frame_period_(p.get_double("frame_period")),
        heading_bias_(p.get_double("heading_bias")),
        drop_probability_(p.get_double("drop_probability")),
        latency_(p.get_double("latency")),
        detour_(p.get_double("detour_rate"), p.get_double("detour_duration"), p.get_double("detour_offset")),
        spin_(p.get_double("spin_rate"), p.get_double("spin_duration"), p.get_double("spin_angle")),
        lateral_(p.get_double("lateral_noise"), p.get_double("noise_correlation_time")) {
    if (ctx.mission != nullptr) mission_ = *ctx.mission;
    const double speed = p.get_double("nominal_speed") > 0.0 ? p.get_double("nominal_speed") : ctx.robot->max_linear_velocity;
    dt_ = spacing_ / speed;
    settings_ = route::planner_settings(p, *ctx.robot, ctx.time_limits);
    if (!mission_) logger_.warn("no mission given: the first frame will fail (route needs a goal and a prior map)");
    reset();
  }

  void reset() override {
    follower_.reset();
    planned_ = false;
    failure_.clear();
    history_.clear();
    last_time_.reset();
    lateral_.reset();
    uniform_.reset();
    noise_rng_.seed(derive_seed(seed_, "route/lateral_noise"));
    drop_rng_.seed(derive_seed(seed_, "route/drop"));
    detour_.reset(derive_seed(seed_, "route/detour"));
    spin_.reset(derive_seed(seed_, "route/spin"));
  }

  Guidance propose(const Observation& observation) override {
    if (!planned_) plan();
    Guidance g;
    const Pose2& pose = observation.state.pose;
    if (!failure_.empty()) {
      g.status = Guidance::Status::kFailed;
      g.message = failure_;
      return g;
    }
    const double step = time_step(observation.time);
    const double detour = detour_.step(step);
    const double turn = spin_.step(step);
    const double offset = lateral_.step(step, noise_rng_) + detour;
    const double rotation = heading_bias_ + turn;
    const bool dropped = drop_probability_ > 0.0 && uniform_(drop_rng_) < drop_probability_;
    const Pose2 source_pose = delayed_pose(observation.time, pose);

    follower_->advance(source_pose.position(), search_window_);
    g.goal_reached = norm(pose.position() - *mission_->goal) <= mission_->goal_tolerance;
    // Episodes only: the continuous imperfections (lateral_noise, heading_bias) are not marked.
    g.perturbed = detour != 0.0 || turn != 0.0;
    if (dropped) {
      g.status = Guidance::Status::kNoGuidance;
      g.message = "frame dropped (simulated imperfection drop_probability)";
      return g;
    }
    std::vector<Point2> points{{0.0, 0.0}};
    for (const Point2& w : follower_->waypoints_ahead(source_pose.position(), waypoints_, spacing_))
      points.push_back(source_pose.inverse_transform(w));
    apply_imperfections(points, offset, rotation);
    g.trajectory = Trajectory::from_points(points, dt_, Frame::kRobot, pose);
    if (g.trajectory.size() == 1) g.trajectory.poses[0].theta = 0.0;
    return g;
  }

 private:
  void plan() {
    if (!mission_) throw std::runtime_error("route guidance needs a mission (start, goal, prior map); none was given");
    if (!mission_->goal) throw std::runtime_error("route guidance needs a mission goal; the mission has none");
    if (!mission_->prior)
      throw std::runtime_error("route guidance needs the mission's prior map to plan on; the mission has none");
    planned_ = true;
    // Every method of a trial plans on the same prior map object with the same seed: they share
    // one plan (exact, docs/algorithms.md).
    const route::PlanKey key{mission_->start.position(), *mission_->goal, settings_, seed_};
    const route::PlanResult r = route::PlanCache::shared().get(mission_->prior, key, [&] {
      return route::plan_route(*mission_->prior, key.start, key.goal, settings_, seed_, logger_);
    });
    if (!r.ok) {
      failure_ = "route planning failed: " + r.message;
      logger_.error(failure_);
      return;
    }
    logger_.info(r.message);
    follower_.emplace(r.path);
  }

  double time_step(double time) {
    double step = frame_period_;
    if (last_time_ && std::isfinite(time) && time > *last_time_) step = time - *last_time_;
    if (std::isfinite(time)) last_time_ = time;
    return step;
  }

  // The pose `latency_` seconds before `time` (the latest recorded pose not newer than that;
  // the oldest one while the history is shorter than the latency).
  Pose2 delayed_pose(double time, const Pose2& pose) {
    if (latency_ <= 0.0) return pose;
    history_.push_back({time, pose});
    while (history_.size() > 1 && history_[1].first <= time - latency_) history_.pop_front();
    return history_.front().second;
  }

  // Lateral offset (along each waypoint's left normal) and rotation about the robot (heading
  // bias and turns away); the first point stays at the robot.
  void apply_imperfections(std::vector<Point2>& points, double offset, double rotation) const {
    if (offset != 0.0 && points.size() > 1) {
      const std::vector<Point2> exact = points;
      for (std::size_t k = 1; k < exact.size(); ++k) {
        const Point2 d = exact[k] - exact[k - 1];
        const double n = norm(d);
        if (n > 0.0) points[k] = exact[k] + offset * Point2{-d.y / n, d.x / n};
      }
    }
    if (rotation != 0.0) {
      const double c = std::cos(rotation), s = std::sin(rotation);
      for (Point2& q : points) q = {c * q.x - s * q.y, s * q.x + c * q.y};
    }
  }

  Logger logger_;
  std::uint64_t seed_;
  std::optional<MissionContext> mission_;
  route::PlannerSettings settings_;
  std::size_t waypoints_;
  double spacing_;
  double dt_ = 1.0;
  double search_window_;
  double frame_period_;
  double heading_bias_;
  double drop_probability_;
  double latency_;
  route::ImperfectionEpisodes detour_;  // lateral shifts (m)
  route::ImperfectionEpisodes spin_;    // rotations about the robot (rad)
  OrnsteinUhlenbeck lateral_;
  std::mt19937_64 noise_rng_;
  std::mt19937_64 drop_rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::optional<route::RouteFollower> follower_;
  bool planned_ = false;
  std::string failure_;
  std::deque<std::pair<double, Pose2>> history_;
  std::optional<double> last_time_;
};

}  // namespace
}  // namespace saferpath

SAFERPATH_REGISTER_PLUGIN(saferpath::RouteGuidance, "route",
                          "Plans once per episode on the prior map with OMPL and follows that route (surrogate guidance)")
