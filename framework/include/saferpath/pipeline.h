#pragma once
// The pipeline: one plugin per stage, frame-rate planning and control-rate tracking.

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "saferpath/command.h"
#include "saferpath/decision.h"
#include "saferpath/depth_estimator.h"
#include "saferpath/guidance_source.h"
#include "saferpath/logger.h"
#include "saferpath/mission.h"
#include "saferpath/observation.h"
#include "saferpath/parameters.h"
#include "saferpath/plugin_context.h"
#include "saferpath/refiner.h"
#include "saferpath/robot_description.h"
#include "saferpath/safety_supervisor.h"
#include "saferpath/stage_timings.h"
#include "saferpath/tracker.h"
#include "saferpath/traversability_mapper.h"

namespace saferpath {

class PluginRegistry;

// Everything one frame produced (all trajectories in the robot frame at capture, except
// `decision`, which the pipeline has converted to the odom frame).
struct FrameReport {
  std::uint64_t sequence = 0;
  Guidance guidance;
  std::shared_ptr<const ScoreField> field;  // null if the mapper failed
  Refinement refinement;
  int refined_samples = 0;  // refiner calls this frame: 1, or up to the sample count with
                            // sample_choice kSafestFeasible; 0 if the frame ended before refinement
  Decision decision;        // odom frame for kTrack
  bool stage_failed = false;  // a stage threw or returned non-finite values
  std::string failure;        // which stage and why
  std::array<double, kPipelineStageCount> seconds{};  // wall time per stage this frame
};

// What one control tick produced.
struct ControlReport {
  Command command;          // finite, within the robot's limits
  Decision::Action action = Decision::Action::kStop;
  TrackerOutput tracker;    // valid when action == kTrack
  std::string reason;       // why the command is what it is
  double seconds = 0.0;     // tracker wall time
  bool from_frame = false;  // the command follows a frame's decision (not "no frame yet" or a
                            // stale decision); then `frame` is that frame's sequence
  std::uint64_t frame = 0;
};

// Composes guidance → mapper → refiner → supervisor per frame, and the tracker per control
// tick. Keeps the latest decision in the odom frame so the tracker may run faster than the
// camera. Any stage that throws or returns non-finite values yields a stop decision with a
// logged reason; a decision older than `decision_timeout` is replaced by a stop. With
// `concurrent_mapper`, on_frame() runs the mapper on a second thread while the guidance runs on
// the caller's (the two stages share nothing but the observation); it joins it before it
// returns, whatever the guidance did.
//
// Thread-safety: on_frame() and on_control() may run at the same time on two threads (a
// planning thread and a control loop, as on a robot: a slow frame never delays a command);
// each of them on one thread at a time. The latest decision and the timings are guarded;
// decision() and timings() return copies and may be called from any thread. reset() and
// last_frame() belong to the planning thread (reset() with neither call running).
class Pipeline {
 public:
  // Builds every stage from a validated `pipeline:` section. Throws PluginError/ConfigError.
  // `seed` is the run seed; each stage gets derive_seed(seed, "<key_path>"). `mission` (start,
  // goal, prior map) is handed to every stage's PluginContext; it may be null. `time_limits`
  // goes to every stage's PluginContext (kBudgetsOnly: results independent of machine speed).
  Pipeline(const Parameters& pipeline_section, RobotDescription robot, const PluginRegistry& registry, Logger logger,
           std::uint64_t seed, std::shared_ptr<const MissionContext> mission = nullptr,
           TimeLimits time_limits = TimeLimits::kEnforced);
  ~Pipeline();

  // Runs the frame-rate stages on `observation` and updates the latest decision.
  const FrameReport& on_frame(const Observation& observation);

  // Computes the command for `state` from the latest decision.
  ControlReport on_control(const RobotState& state);

  // The latest decision (kTrack trajectories in the odom frame); kStop before the first frame.
  Decision decision() const;
  // What the latest on_frame() produced (the planning thread's).
  const FrameReport& last_frame() const { return last_frame_; }
  // A copy of the wall-time statistics of every stage so far.
  StageTimings timings() const;
  const RobotDescription& robot() const { return *robot_; }

  // Resets every stage and forgets the latest decision (start of an episode).
  void reset();

  // The plugin names, e.g. {"fixed", "none", "passthrough", "passthrough", "pd"}.
  const std::array<std::string, kPipelineStageCount>& plugin_names() const { return names_; }

 private:
  void fail_frame(const std::string& stage, const std::string& why);
  Command clamp(const Command& command) const;

  std::unique_ptr<const RobotDescription> robot_;  // outlives the stages below
  std::shared_ptr<const MissionContext> mission_;  // idem
  Logger logger_;
  std::unique_ptr<GuidanceSource> guidance_;
  std::unique_ptr<TraversabilityMapper> mapper_;
  std::unique_ptr<Refiner> refiner_;
  std::unique_ptr<SafetySupervisor> supervisor_;
  std::unique_ptr<Tracker> tracker_;
  std::array<std::string, kPipelineStageCount> names_;
  double decision_timeout_ = 1.0;
  bool stop_on_goal_ = true;
  bool concurrent_mapper_ = false;
  FrameReport last_frame_;  // the planning thread's
  mutable std::mutex state_mutex_;  // guards the four members below
  Decision decision_;
  double decision_time_ = 0.0;
  std::uint64_t decision_frame_ = 0;
  bool has_decision_ = false;
  StageTimings timings_;
};

}  // namespace saferpath
