#pragma once
// Command latency: when a command computed by the pipeline takes effect on the robot.

#include <cstddef>
#include <deque>

#include "saferpath/command.h"
#include "saferpath/parameters.h"

namespace saferpath::sim {

// How long after its computation starts a command takes effect.
//   kNone:     immediately (delay 0).
//   kFixed:    after `delay` seconds.
//   kMeasured: after compute_scale × the measured compute time + `delay` seconds, so a slow
//              planner costs the robot reaction time, as on hardware.
// A plain value; thread-safe.
struct LatencyModel {
  enum class Kind { kNone, kFixed, kMeasured };
  Kind kind = Kind::kNone;
  double delay = 0.0;          // seconds, >= 0 (fixed, and the transport part of measured)
  double compute_scale = 1.0;  // >= 0: measured compute time × this (e.g. a slower computer)

  // The delay (seconds, >= 0) of a command whose computation took `compute_time` seconds
  // (negative or non-finite compute times count as 0).
  double delay_for(double compute_time) const;

  // From a validated latency section (latency_schema()).
  static LatencyModel from_parameters(const Parameters& latency);
};

// The schema of a latency section: `model` (none|fixed|measured), `delay`, `compute_scale`.
ParameterSchema latency_schema();

// The queue of commands between the pipeline and the simulated robot. The runner pushes each
// command with the time its computation started and how long it took, and asks at every
// physics step which command is in effect.
//
// Order: commands take effect in order of their effective time; a command that becomes
// effective after a command computed later has already taken effect is stale and dropped
// (a robot never reverts to an older decision).
//
// Thread-safety: not thread-safe (one queue per trial).
class CommandQueue {
 public:
  // `initial` is in effect until the first queued command takes effect.
  explicit CommandQueue(LatencyModel model, Command initial = Command::stop());

  // Queues `command`, computed starting at `time` (seconds) for `compute_time` seconds.
  // Returns its effective time, time + model.delay_for(compute_time).
  double push(const Command& command, double time, double compute_time);

  // The command in effect at `time` (seconds): applies every queued command whose effective
  // time is <= time. Calls must use non-decreasing times.
  Command active(double time);

  // Commands queued but not yet in effect.
  std::size_t pending() const { return queue_.size(); }
  const LatencyModel& model() const { return model_; }

 private:
  struct Timed {
    Command command;
    double computed_at = 0.0;
    double effective_at = 0.0;
  };
  LatencyModel model_;
  Command current_;
  double current_computed_at_ = -1e300;
  std::deque<Timed> queue_;  // sorted by effective time (stable for equal times)
};

}  // namespace saferpath::sim
