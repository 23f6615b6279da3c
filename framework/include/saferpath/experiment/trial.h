#pragma once
// One closed-loop trial: one method on one seeded world.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "saferpath/experiment/experiment_spec.h"
#include "saferpath/observation.h"
#include "saferpath/pipeline.h"
#include "saferpath/sim/world.h"
#include "saferpath/stage_timings.h"

namespace saferpath::experiment {

// The outcome of one trial. Everything here is deterministic given the experiment and seed
// (unless a method uses the measured-latency model, whose delays follow real compute time).
struct TrialRecord {
  std::string method;
  int trial = 0;
  std::uint64_t seed = 0;            // the trial seed (world and plugins)
  bool success = false;
  bool solvable = true;              // a collision-free way to success exists (sim::reachable, 2 cm grid)
  std::string outcome;               // outcome_name(): "success", "collision", "stuck" or "timeout"
  double time = 0.0;                 // simulated seconds until success, or the time limit
  double last_progress = 0.0;        // simulated time of the last progress towards success (seconds)
  double path_length = 0.0;          // metres
  int collisions = 0;                // contact episodes
  double min_clearance = 0.0;        // metres (footprint to the nearest obstacle)
  int emergency_activations = 0;     // switches into an emergency rotation or stop
  int frames = 0;                    // camera frames processed
  int failed_frames = 0;             // frames in which a stage failed (the robot stopped)
  Pose2 final_pose;
  std::vector<Point2> path;          // robot positions, one per camera frame, plus the final one
  std::vector<Point2> collision_points;
};

// Wall-time statistics of one trial, per pipeline stage (not deterministic; kept apart).
struct TrialTimings {
  std::string method;
  int trial = 0;
  std::array<double, kPipelineStageCount> p50{}, p99{}, max{};  // seconds
  std::array<std::size_t, kPipelineStageCount> count{};
};

struct TrialResult {
  TrialRecord record;
  TrialTimings timings;
};

// How a trial ended, judged at its end (time limit or success); the categories are exclusive.
enum class Outcome {
  kSuccess,    // the success rule held
  kCollision,  // failed, and the robot is in contact at the end or a contact began since its last progress
  kStuck,      // failed, no contact since its last progress, and no progress for the last stuck_time seconds
  kTimeout,    // failed while still making progress within the last stuck_time seconds
};
constexpr std::size_t kOutcomeCount = 4;

// "success", "collision", "stuck", "timeout".
const char* outcome_name(Outcome outcome);

// The Outcome named `name` (outcome_name()); throws std::invalid_argument for any other text.
Outcome outcome_from_name(const std::string& name);

// The rule above: `time` the trial's end, `last_progress` the time of its last progress,
// `last_contact_start` the start of its latest contact episode (negative: none).
Outcome classify_outcome(bool success, bool in_contact_at_end, double last_contact_start, double last_progress,
                         double time, double stuck_time);

// How far `p` is from success under the experiment's rule (metres; 0 once it holds): the
// distance to the goal's tolerance disc, or to the nearest edge of the region to leave.
double distance_to_success(const ExperimentSpec& spec, Point2 p);

// The seed of trial `index` of an experiment with seed `experiment_seed`.
std::uint64_t trial_seed(std::uint64_t experiment_seed, int index);

// Called after every camera frame of a trial with the observation and what the pipeline made
// of it (for figures; it must not change the trial).
using FrameObserver = std::function<void(const Observation&, const FrameReport&)>;

// Whether trial `index`'s world (prior and unseen obstacles) leaves a collision-free way from
// the start to success for the robot's circumscribed disc: sim::reachable on a 2 cm grid over
// the world, the start, the goal or region, plus 1 m. The same for every method; ~50 ms.
bool trial_solvable(const ExperimentSpec& spec, int index);

// What every method of one trial shares: the world (drawn from the trial seed), the mission on
// it (start, goal, and the world's prior layer as one PriorMap object — so the methods' `route`
// guidance plans once, plugins/guidance/route/plan_cache.h) and the trial's solvability.
// Immutable; shared between threads.
struct TrialWorld {
  int index = 0;
  sim::World world;
  std::shared_ptr<const MissionContext> mission;
  bool solvable = true;  // trial_solvable()
};

// Builds trial `index`'s TrialWorld (solvability included, ~50 ms).
std::shared_ptr<const TrialWorld> make_trial_world(const ExperimentSpec& spec, int index);

// Runs method `method` of `spec` on trial `index`. Configuration problems throw; run-time
// failures of stages are part of the result (the pipeline stops the robot). `on_frame`, when
// set, sees every frame. `shared`: the trial's make_trial_world() when the caller has it (the
// runner builds it once per trial, not once per method); built here when null. The record is
// the same either way.
TrialResult run_trial(const ExperimentSpec& spec, std::size_t method, int index, const PluginRegistry& registry,
                      const Logger& logger, const FrameObserver& on_frame = {},
                      std::shared_ptr<const TrialWorld> shared = nullptr);

}  // namespace saferpath::experiment
