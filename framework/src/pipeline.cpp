#include "saferpath/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <sstream>
#include <string>

#include "saferpath/plugin_registry.h"
#include "saferpath/random.h"
#include "saferpath/tube.h"

namespace saferpath {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// How one stage's call went: its wall time and, if it threw, why.
struct StageOutcome {
  double seconds = 0.0;
  std::string error;  // empty: it returned
};

// Calls `body`, timing it and catching what it throws (any thread).
template <class Body>
StageOutcome run_stage(Body&& body) {
  StageOutcome out;
  const auto start = Clock::now();
  try {
    body();
  } catch (const std::exception& e) {
    out.error = std::string("threw: ") + e.what();
  } catch (...) {
    out.error = "threw an unknown exception";
  }
  out.seconds = seconds_since(start);
  return out;
}

template <class T>
std::unique_ptr<T> make_stage(const Parameters& section, const char* key, const PluginContext& root,
                              std::string& name) {
  const PluginBlock& block = section.get_plugin(key);
  name = block.plugin;
  return root.create<T>(block, std::string("pipeline.") + key);
}

}  // namespace

Pipeline::Pipeline(const Parameters& section, RobotDescription robot, const PluginRegistry& registry, Logger logger,
                   std::uint64_t seed, std::shared_ptr<const MissionContext> mission, TimeLimits time_limits)
    : robot_(std::make_unique<const RobotDescription>(std::move(robot))),
      mission_(std::move(mission)),
      logger_(logger.child("pipeline")) {
  PluginContext root;  // the stages' parent: instance "", the run's seed and logger
  root.robot = robot_.get();
  root.logger = logger;
  root.seed = seed;
  root.registry = &registry;
  root.mission = mission_.get();
  root.time_limits = time_limits;
  guidance_ = make_stage<GuidanceSource>(section, "guidance", root, names_[0]);
  mapper_ = make_stage<TraversabilityMapper>(section, "mapper", root, names_[1]);
  refiner_ = make_stage<Refiner>(section, "refiner", root, names_[2]);
  supervisor_ = make_stage<SafetySupervisor>(section, "supervisor", root, names_[3]);
  tracker_ = make_stage<Tracker>(section, "tracker", root, names_[4]);
  decision_timeout_ = section.get_double("decision_timeout");
  stop_on_goal_ = section.get_bool("stop_on_goal");
  concurrent_mapper_ = section.get_bool("concurrent_mapper");
  decision_ = Decision::stop("no frame processed yet");
}

Pipeline::~Pipeline() = default;

void Pipeline::reset() {
  guidance_->reset();
  mapper_->reset();
  refiner_->reset();
  supervisor_->reset();
  tracker_->reset();
  last_frame_ = FrameReport{};
  const std::lock_guard<std::mutex> lock(state_mutex_);
  decision_ = Decision::stop("no frame processed yet");
  has_decision_ = false;
  timings_.clear();
}

Decision Pipeline::decision() const {
  const std::lock_guard<std::mutex> lock(state_mutex_);
  return decision_;
}

StageTimings Pipeline::timings() const {
  const std::lock_guard<std::mutex> lock(state_mutex_);
  return timings_;
}

void Pipeline::fail_frame(const std::string& stage, const std::string& why) {
  last_frame_.stage_failed = true;
  last_frame_.failure = stage + ": " + why;
  last_frame_.decision = Decision::stop(stage + " failed: " + why);
  last_frame_.decision.emergency = true;
  logger_.warn("frame ", last_frame_.sequence, ": ", stage, " failed (", why, "); stopping");
}

const FrameReport& Pipeline::on_frame(const Observation& observation) {
  last_frame_ = FrameReport{};
  FrameReport& r = last_frame_;
  r.sequence = observation.sequence;
  const Pose2 capture = observation.state.pose;
  const auto finish = [&]() -> const FrameReport& {
    if (r.decision.action == Decision::Action::kTrack) r.decision.trajectory = r.decision.trajectory.to_odom();
    if (logger_.enabled(LogLevel::kDebug))
      logger_.debug("frame ", r.sequence, " t=", observation.time, ": ", to_string(r.decision.action), " (",
                    r.decision.reason, "); refinement ",
                    r.refinement.status.empty() ? "-" : r.refinement.brief_report());
    const std::lock_guard<std::mutex> lock(state_mutex_);
    decision_ = r.decision;
    decision_time_ = observation.time;
    decision_frame_ = r.sequence;
    has_decision_ = true;
    return r;
  };
  // Records one stage's outcome; returns false (after fail_frame) if it threw.
  const auto settle = [&](PipelineStage stage, const StageOutcome& outcome) {
    r.seconds[static_cast<std::size_t>(stage)] = outcome.seconds;
    {
      const std::lock_guard<std::mutex> lock(state_mutex_);
      timings_.record(stage, outcome.seconds);
    }
    if (!outcome.error.empty()) fail_frame(to_string(stage), outcome.error);
    return outcome.error.empty();
  };
  // Runs one stage on this thread, timing it.
  const auto run = [&](PipelineStage stage, auto&& body) { return settle(stage, run_stage(body)); };

  // The mapper of a concurrent frame starts now, on its own thread; it is joined below before
  // this frame's field is used, or by `mapping`'s destructor on every early return.
  std::future<StageOutcome> mapping;
  if (concurrent_mapper_ && observation.state.is_finite())
    mapping = std::async(std::launch::async,
                         [this, &r, &observation] { return run_stage([&] { r.field = mapper_->map(observation); }); });

  if (!observation.state.is_finite()) {
    fail_frame("observation", "non-finite robot state");
    return finish();
  }

  // 1. Guidance.
  if (!run(PipelineStage::kGuidance, [&] { r.guidance = guidance_->propose(observation); })) return finish();
  r.guidance.source = names_[0];
  Trajectory& guide = r.guidance.trajectory;
  if (r.guidance.status == Guidance::Status::kFailed) {
    fail_frame("guidance", r.guidance.message.empty() ? "reported failure" : r.guidance.message);
    return finish();
  }
  if (r.guidance.status == Guidance::Status::kNoGuidance) {
    r.decision = Decision::stop("no guidance" + (r.guidance.message.empty() ? "" : ": " + r.guidance.message));
    return finish();
  }
  if (stop_on_goal_ && r.guidance.goal_reached) {
    r.decision = Decision::stop("goal reached");
    return finish();
  }
  if (guide.frame != Frame::kRobot) {
    fail_frame("guidance", "trajectory must be in the robot frame at capture");
    return finish();
  }
  guide.capture_pose = capture;
  if (guide.empty() || !guide.is_finite()) {
    fail_frame("guidance", guide.empty() ? "empty trajectory" : "non-finite trajectory");
    return finish();
  }

  // 2. Score field.
  if (mapping.valid() ? !settle(PipelineStage::kMapper, mapping.get())
                      : !run(PipelineStage::kMapper, [&] { r.field = mapper_->map(observation); }))
    return finish();
  if (!r.field) {
    fail_frame("mapper", "returned no score field");
    return finish();
  }

  // 2b. The guidance may ask for its safest sample on this field (and, failing its refinement,
  // for the next safest: `safety_order`).
  const bool choose_safest = r.guidance.sample_choice == Guidance::SampleChoice::kSafest ||
                             r.guidance.sample_choice == Guidance::SampleChoice::kSafestFeasible;
  std::vector<int> safety_order;
  if (choose_safest && !r.guidance.samples.empty()) {
    for (Trajectory& sample : r.guidance.samples) {
      if (sample.frame != Frame::kRobot) {
        fail_frame("guidance", "samples must be in the robot frame at capture");
        return finish();
      }
      sample.capture_pose = capture;
    }
    // Lowest largest tube score over the robot's width; ties: fewest points on obstacles.
    safety_order = rank_by_safety(r.guidance.samples, *r.field, robot_->width, kObstacleBoundary);
    if (safety_order.empty()) {
      fail_frame("guidance", "no finite sample to choose the safest from");
      return finish();
    }
    guide = r.guidance.samples[static_cast<std::size_t>(safety_order.front())];
    r.guidance.chosen_sample = safety_order.front();
  }
  const std::size_t candidates =
      r.guidance.sample_choice == Guidance::SampleChoice::kSafestFeasible ? safety_order.size() : 1;

  // 3. Refinement: of `guide`, then (safest_feasible) of the next safest samples until one is feasible.
  if (!run(PipelineStage::kRefiner, [&] {
        r.refinement = refiner_->refine({guide, *r.field, observation.state});
        r.refined_samples = 1;
        for (std::size_t k = 1; k < candidates && !r.refinement.feasible; ++k) {
          const Trajectory& sample = r.guidance.samples[static_cast<std::size_t>(safety_order[k])];
          Refinement next = refiner_->refine({sample, *r.field, observation.state});
          ++r.refined_samples;
          if (!next.feasible) continue;
          r.refinement = std::move(next);
          guide = sample;
          r.guidance.chosen_sample = safety_order[k];
        }
      }))
    return finish();
  Trajectory& refined = r.refinement.trajectory;
  if (refined.frame != Frame::kRobot) {  // refused, as a guidance in the wrong frame is
    fail_frame("refiner", std::string("returned a trajectory in the ") + to_string(refined.frame) +
                              " frame; a refinement is in the robot frame of the guidance it refines");
    return finish();
  }
  refined.capture_pose = capture;
  if (refined.empty() || !refined.is_finite() || std::isnan(r.refinement.cost)) {
    fail_frame("refiner", refined.empty() ? "empty trajectory" : "non-finite trajectory or cost");
    return finish();
  }

  // 4. Supervision.
  if (!run(PipelineStage::kSupervisor, [&] {
        r.decision = supervisor_->decide({r.refinement, r.guidance, *r.field, observation.state});
      }))
    return finish();
  Decision& d = r.decision;
  if (d.action == Decision::Action::kTrack) {
    if (d.trajectory.frame == Frame::kRobot) d.trajectory.capture_pose = capture;
    if (d.trajectory.empty() || !d.trajectory.is_finite()) {
      fail_frame("supervisor", "track decision with an empty or non-finite trajectory");
      return finish();
    }
  } else if (d.action == Decision::Action::kRotate && !std::isfinite(d.omega)) {
    fail_frame("supervisor", "rotate decision with a non-finite rate");
    return finish();
  }
  return finish();
}

Command Pipeline::clamp(const Command& c) const {
  return {std::clamp(c.v, robot_->min_linear_velocity, robot_->max_linear_velocity),
          std::clamp(c.omega, -robot_->max_angular_velocity, robot_->max_angular_velocity)};
}

ControlReport Pipeline::on_control(const RobotState& state) {
  ControlReport c;
  c.command = Command::stop();
  c.action = Decision::Action::kStop;
  if (!state.is_finite()) {
    c.reason = "non-finite robot state";
    logger_.warn("control: ", c.reason, "; stopping");
    return c;
  }
  // A snapshot of the latest decision: the planning thread may replace it meanwhile.
  Decision decision;
  double decision_time = 0.0;
  {
    const std::lock_guard<std::mutex> lock(state_mutex_);
    if (!has_decision_) {
      c.reason = decision_.reason;
      return c;
    }
    decision = decision_;
    decision_time = decision_time_;
    c.frame = decision_frame_;
  }
  const double age = state.time - decision_time;
  if (age > decision_timeout_) {
    std::ostringstream why;
    why << "latest decision is " << age << " s old (decision_timeout " << decision_timeout_ << " s)";
    c.reason = why.str();
    return c;
  }
  c.from_frame = true;
  c.reason = decision.reason;
  switch (decision.action) {
    case Decision::Action::kStop:
      return c;
    case Decision::Action::kRotate:
      c.action = Decision::Action::kRotate;
      c.command = clamp({0.0, decision.omega});
      return c;
    case Decision::Action::kTrack:
      break;
  }
  const auto start = Clock::now();
  try {
    c.tracker = tracker_->track(decision.trajectory, state);
  } catch (const std::exception& e) {
    c.tracker = TrackerOutput{Command::stop(), {}, false, std::string("threw: ") + e.what()};
  } catch (...) {
    c.tracker = TrackerOutput{Command::stop(), {}, false, "threw an unknown exception"};
  }
  c.seconds = seconds_since(start);
  {
    const std::lock_guard<std::mutex> lock(state_mutex_);
    timings_.record(PipelineStage::kTracker, c.seconds);
  }
  if (!c.tracker.command.is_finite()) {
    c.tracker.ok = false;
    c.tracker.status = "non-finite command";
    c.tracker.command = Command::stop();
  }
  if (!c.tracker.ok) {
    c.reason = "tracker failed: " + c.tracker.status;
    logger_.warn("control: ", c.reason);
  }
  c.action = c.tracker.ok ? Decision::Action::kTrack : Decision::Action::kStop;
  c.command = clamp(c.tracker.command);
  return c;
}

}  // namespace saferpath
