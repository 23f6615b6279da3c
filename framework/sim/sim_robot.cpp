#include "saferpath/sim/sim_robot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "saferpath/unicycle.h"

namespace saferpath::sim {
namespace {

constexpr int kBisections = 40;  // the stop pose is within step / 2^40 of the contact

void check_options(const SimRobotOptions& o) {
  if (!(std::isfinite(o.physics_step) && o.physics_step > 0.0))
    throw std::invalid_argument("sim robot: physics_step must be finite and > 0");
  if (!(std::isfinite(o.contact_distance) && o.contact_distance >= 0.0))
    throw std::invalid_argument("sim robot: contact_distance must be finite and >= 0");
  if (!(std::isfinite(o.release_distance) && o.release_distance >= o.contact_distance))
    throw std::invalid_argument("sim robot: release_distance must be finite and >= contact_distance");
  if (!(std::isfinite(o.collision_resolution) && o.collision_resolution > 0.0))
    throw std::invalid_argument("sim robot: collision_resolution must be finite and > 0");
}

}  // namespace

SimRobot::SimRobot(World world, RobotDescription robot, RobotState start, SimRobotOptions options)
    : world_(std::move(world)), robot_(std::move(robot)), options_(options), state_(start) {
  check_options(options_);
  if (!state_.is_finite()) throw std::invalid_argument("sim robot: the start state must be finite");
  const Nearest nearest = world_.nearest_to_footprint(state_.pose, robot_.footprint, options_.layers);
  if (nearest.distance < 0.0)
    throw std::invalid_argument("sim robot: the start pose overlaps obstacle " +
                                world_.obstacles()[static_cast<std::size_t>(nearest.obstacle)].source);
  clearance_ = min_clearance_ = nearest.distance;
  if (clearance_ <= options_.contact_distance) {
    in_contact_ = true;
    collisions_.push_back({state_.time, state_.pose, nearest.obstacle});
  }
}

void SimRobot::step(const Command& command) {
  const double dt = options_.physics_step;
  const Command requested = command.is_finite() ? command : Command::stop();
  const RobotState next = step_unicycle(state_, requested, robot_, dt);
  const double v = next.v, omega = next.omega;
  const Pose2 start = state_.pose;
  const Footprint& footprint = robot_.footprint;
  auto clearance_at = [&](const Pose2& p) { return world_.footprint_clearance(p, footprint, options_.layers); };

  // No point of the footprint moves farther than this during the step.
  const double motion = (std::abs(v) + std::abs(omega) * footprint.circumscribed_radius()) * dt;
  blocked_ = false;
  Pose2 end = next.pose;
  double lowest = clearance_;  // smallest clearance met during the step
  if (motion > 0.0 && clearance_ <= motion + options_.contact_distance) {
    // Near an obstacle: check sub-steps, and stop at the first overlap by bisection.
    const int n = std::max(1, static_cast<int>(std::ceil(motion / options_.collision_resolution)));
    double free_time = 0.0;
    Pose2 free_pose = start;
    for (int k = 1; k <= n; ++k) {
      const double t = dt * k / n;
      const Pose2 p = integrate_unicycle(start, v, omega, t);
      const double c = clearance_at(p);
      if (c >= 0.0) {
        path_length_ += norm(p.position() - free_pose.position());
        free_time = t, free_pose = p;
        lowest = std::min(lowest, c);
        continue;
      }
      double lo = free_time, hi = t;
      Pose2 lo_pose = free_pose;
      for (int b = 0; b < kBisections; ++b) {
        const double mid = 0.5 * (lo + hi);
        const Pose2 q = integrate_unicycle(start, v, omega, mid);
        if (clearance_at(q) >= 0.0) {
          lo = mid, lo_pose = q;
        } else {
          hi = mid;
        }
      }
      path_length_ += norm(lo_pose.position() - free_pose.position());
      free_pose = lo_pose;
      blocked_ = true;
      break;
    }
    end = free_pose;
  } else {
    path_length_ += norm(end.position() - start.position());
  }

  state_.pose = end;
  state_.time = next.time;
  state_.v = blocked_ ? 0.0 : v;
  state_.omega = blocked_ ? 0.0 : omega;

  const Nearest nearest = world_.nearest_to_footprint(end, footprint, options_.layers);
  clearance_ = nearest.distance;
  lowest = std::min(lowest, clearance_);
  min_clearance_ = std::min(min_clearance_, clearance_);
  if (!in_contact_ && lowest <= options_.contact_distance) {
    in_contact_ = true;
    collisions_.push_back({state_.time, state_.pose, nearest.obstacle});
  } else if (in_contact_ && clearance_ > options_.release_distance) {
    in_contact_ = false;
  }
}

}  // namespace saferpath::sim
