#include "saferpath/experiment/trial.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "saferpath/pipeline.h"
#include "saferpath/random.h"
#include "saferpath/sim/camera_renderer.h"
#include "saferpath/sim/latency.h"
#include "saferpath/sim/reachability.h"
#include "saferpath/sim/sim_robot.h"
#include "saferpath/sim/world.h"
#include "saferpath/sim/world_prior_map.h"

namespace saferpath::experiment {

std::uint64_t trial_seed(std::uint64_t experiment_seed, int index) {
  return derive_seed(experiment_seed, "trial/" + std::to_string(index));
}

const char* outcome_name(Outcome outcome) {
  switch (outcome) {
    case Outcome::kSuccess: return "success";
    case Outcome::kCollision: return "collision";
    case Outcome::kStuck: return "stuck";
    case Outcome::kTimeout: return "timeout";
  }
  return "timeout";
}

Outcome outcome_from_name(const std::string& name) {
  for (std::size_t i = 0; i < kOutcomeCount; ++i)
    if (name == outcome_name(static_cast<Outcome>(i))) return static_cast<Outcome>(i);
  throw std::invalid_argument("unknown trial outcome '" + name + "' (success, collision, stuck, timeout)");
}

Outcome classify_outcome(bool success, bool in_contact_at_end, double last_contact_start, double last_progress,
                         double time, double stuck_time) {
  if (success) return Outcome::kSuccess;
  if (in_contact_at_end || (last_contact_start >= 0.0 && last_contact_start >= last_progress))
    return Outcome::kCollision;
  return time - last_progress >= stuck_time ? Outcome::kStuck : Outcome::kTimeout;
}

double distance_to_success(const ExperimentSpec& spec, Point2 p) {
  if (spec.success == SuccessRule::kReachGoal) return std::max(0.0, norm(p - spec.goal) - spec.goal_tolerance);
  if (!spec.region.contains(p)) return 0.0;
  return std::min(std::min(p.x - spec.region.min.x, spec.region.max.x - p.x),
                  std::min(p.y - spec.region.min.y, spec.region.max.y - p.y));
}

namespace {

bool succeeded(const ExperimentSpec& spec, Point2 p) {
  if (spec.success == SuccessRule::kReachGoal) return norm(p - spec.goal) <= spec.goal_tolerance;
  return !spec.region.contains(p);
}

bool solvable_in(const ExperimentSpec& spec, const sim::World& world) {
  Bounds2 area = world.bounds();
  area = area.united({spec.start.position(), spec.start.position()});
  if (spec.has_goal) area = area.united({spec.goal, spec.goal});
  if (spec.success == SuccessRule::kLeaveRegion) area = area.united(spec.region);
  area = {{area.min.x - 1.0, area.min.y - 1.0}, {area.max.x + 1.0, area.max.y + 1.0}};
  return sim::reachable(world, area, spec.robot.footprint.circumscribed_radius(), 0.02, spec.start.position(),
                        [&](Point2 p) { return succeeded(spec, p); });
}

}  // namespace

bool trial_solvable(const ExperimentSpec& spec, int index) {
  return solvable_in(spec, sim::World::from_parameters(spec.scene, trial_seed(spec.seed, index)));
}

std::shared_ptr<const TrialWorld> make_trial_world(const ExperimentSpec& spec, int index) {
  auto trial = std::make_shared<TrialWorld>();
  trial->index = index;
  // Paired trials: the world depends on the trial only, never on the method.
  trial->world = sim::World::from_parameters(spec.scene, trial_seed(spec.seed, index));
  auto mission = std::make_shared<MissionContext>();
  mission->start = spec.start;
  if (spec.has_goal) mission->goal = spec.goal;
  mission->goal_tolerance = spec.goal_tolerance;
  mission->prior = std::make_shared<sim::WorldPriorMap>(trial->world);
  trial->mission = std::move(mission);
  trial->solvable = solvable_in(spec, trial->world);
  return trial;
}

TrialResult run_trial(const ExperimentSpec& spec, std::size_t method_index, int index,
                      const PluginRegistry& registry, const Logger& logger, const FrameObserver& on_frame,
                      std::shared_ptr<const TrialWorld> shared) {
  const MethodSpec& method = spec.methods.at(method_index);
  const std::uint64_t seed = trial_seed(spec.seed, index);
  if (shared == nullptr) shared = make_trial_world(spec, index);
  if (shared->index != index) throw std::invalid_argument("run_trial: the shared world is another trial's");
  const sim::World& world = shared->world;
  const std::shared_ptr<const MissionContext>& mission = shared->mission;
  // Solver time limits bind only where compute time is part of the experiment (measured
  // latency); otherwise the results depend on the configuration and seed alone.
  const TimeLimits time_limits =
      method.latency.kind == sim::LatencyModel::Kind::kMeasured ? TimeLimits::kEnforced : TimeLimits::kBudgetsOnly;
  Pipeline pipeline(method.pipeline, spec.robot, registry, logger.child(method.name), seed, mission, time_limits);

  RobotState start;
  start.pose = spec.start;
  sim::SimRobotOptions options;
  options.physics_step = 1.0 / spec.physics_rate;
  sim::SimRobot robot(world, spec.robot, start, options);
  const sim::CameraRenderer renderer(spec.robot.camera);
  sim::RenderedFrame frame;
  sim::CommandQueue queue(method.latency);

  TrialResult result;
  TrialRecord& r = result.record;
  r.method = method.name;
  r.trial = index;
  r.seed = seed;
  r.solvable = shared->solvable;
  // Progress: a new closest approach to success by at least progress_distance.
  double closest = distance_to_success(spec, spec.start.position());
  const double dt = options.physics_step;
  const long steps = static_cast<long>(std::ceil(spec.time_limit / dt));
  const double frame_period = 1.0 / spec.frame_rate, control_period = 1.0 / spec.control_rate;
  double next_frame = 0.0, next_control = 0.0, last_frame_compute = 0.0;
  bool in_emergency = false;
  std::uint64_t sequence = 0;
  for (long step = 0; step <= steps; ++step) {
    const double t = step * dt;
    const RobotState& state = robot.state();
    const double remaining = distance_to_success(spec, state.pose.position());
    if (remaining <= closest - spec.progress_distance) {
      closest = remaining;
      r.last_progress = t;
    }
    if (succeeded(spec, state.pose.position())) {
      r.success = true;
      r.last_progress = t;
      r.time = t;
      break;
    }
    if (step == steps) {
      r.time = t;
      break;
    }
    double compute = 0.0;
    if (t + 1e-9 >= next_frame) {
      frame = renderer.render(world, state.pose);  // fresh buffers: a stage may keep the frame
      Observation obs;
      obs.sequence = sequence++;
      obs.time = t;
      obs.rgb = frame.rgb;
      obs.depth = frame.depth;
      obs.state = state;
      obs.state.time = t;
      const FrameReport& f = pipeline.on_frame(obs);
      if (on_frame) on_frame(obs, f);
      ++r.frames;
      r.failed_frames += f.stage_failed ? 1 : 0;
      const bool emergency = f.decision.emergency || f.decision.action == Decision::Action::kRotate;
      if (emergency && !in_emergency) ++r.emergency_activations;
      in_emergency = emergency;
      for (double s : f.seconds) compute += s;
      last_frame_compute = compute;
      r.path.push_back(state.pose.position());
      next_frame += frame_period;
    }
    if (t + 1e-9 >= next_control) {
      RobotState now = state;
      now.time = t;
      const ControlReport c = pipeline.on_control(now);
      // The plan behind this command cost the frame's compute time (measured-latency model).
      queue.push(c.command, t, compute > 0.0 ? compute + c.seconds : last_frame_compute + c.seconds);
      next_control += control_period;
    }
    robot.step(queue.active(t));
  }
  r.path.push_back(robot.state().pose.position());
  r.final_pose = robot.state().pose;
  r.path_length = robot.path_length();
  r.collisions = robot.collision_count();
  r.min_clearance = robot.min_clearance();
  for (const sim::CollisionEvent& e : robot.collisions()) r.collision_points.push_back(e.pose.position());
  const double last_contact = robot.collisions().empty() ? -1.0 : robot.collisions().back().time;
  r.outcome = outcome_name(
      classify_outcome(r.success, robot.in_contact(), last_contact, r.last_progress, r.time, spec.stuck_time));

  TrialTimings& timings = result.timings;
  timings.method = method.name;
  timings.trial = index;
  const StageTimings stage_timings = pipeline.timings();
  for (std::size_t s = 0; s < kPipelineStageCount; ++s) {
    const auto stage = static_cast<PipelineStage>(s);
    timings.count[s] = stage_timings.count(stage);
    timings.p50[s] = stage_timings.quantile(stage, 0.5);
    timings.p99[s] = stage_timings.quantile(stage, 0.99);
    timings.max[s] = stage_timings.quantile(stage, 1.0);
  }
  return result;
}

}  // namespace saferpath::experiment
