#pragma once
// Per-method statistics of an experiment's trials, and the tables written from them.

#include <array>
#include <string>
#include <vector>

#include "saferpath/experiment/paired_statistics.h"
#include "saferpath/experiment/trial.h"

namespace saferpath::experiment {

struct Interval {
  double low = 0.0, high = 0.0;
};

// The Wilson score interval of a binomial proportion (successes of n) at normal quantile z
// (1.96 for 95 %). n = 0 gives [0, 1].
Interval wilson_interval(int successes, int n, double z = 1.959963984540054);

struct MethodSummary {
  std::string method, label;
  int trials = 0, successes = 0;
  double success_rate = 0.0;
  Interval success_ci;                     // 95 % Wilson
  int solvable = 0, solvable_successes = 0; // trials with a collision-free way to success, and their successes
  double collisions_mean = 0.0, collisions_sd = 0.0;
  double time_mean = 0.0, time_sd = 0.0;   // over successful trials
  double path_mean = 0.0;                  // metres, over all trials
  double clearance_mean = 0.0, clearance_min = 0.0;
  double emergency_mean = 0.0;
  std::array<double, kPipelineStageCount> p50_ms{}, p99_ms{};  // median of trial p50s, max of trial p99s
  std::array<int, kOutcomeCount> outcomes{};  // trials per Outcome (success, collision, stuck, timeout)
  // Goal missions only (success: goal; zero otherwise): the failed trials, their closest approach to the goal
  // (closest_approach of the recorded path; median, min, max) and the near misses among them,
  // those whose closest approach is within near_miss_radius(spec).
  int failed = 0, near_misses = 0;
  double failed_closest_median = 0.0, failed_closest_min = 0.0, failed_closest_max = 0.0;
  // Against the experiment's first method, over the trials both have (none for the first method
  // itself): McNemar on success (only_first = the reference's wins), and the mean paired
  // difference of collisions per trial (this method minus the reference) with a seeded 95 %
  // bootstrap interval (derive_seed(seed, "bootstrap/<method>"), 10 000 resamples).
  bool paired = false;
  McNemarResult success_test;
  PairedDifference collision_difference;
};

// The radius of a near miss: twice the mission's goal tolerance (a failed trial that came this
// close turned away, or stopped, within one more tolerance of success).
double near_miss_radius(const ExperimentSpec& spec);

// Statistics per method, in the experiment's method order. Records of other methods are ignored;
// a record whose outcome is not an Outcome name throws std::invalid_argument.
std::vector<MethodSummary> summarize(const ExperimentSpec& spec, const std::vector<TrialRecord>& records,
                                     const std::vector<TrialTimings>& timings);

std::string summary_csv(const std::vector<MethodSummary>& summaries);

// The records as a flat table, one row per (trial, method) in the given order: trial, method,
// outcome, success, time_s, path_length_m, collisions, min_clearance_m, final_x_m, final_y_m,
// final_yaw_rad, emergency_activations, failed_frames, solvable, seed, closest_to_goal_m (the
// path's closest approach to spec's goal; empty unless success is reaching a goal) (trials.csv). Method names are
// quoted when they hold a comma or a quote.
std::string trials_csv(const ExperimentSpec& spec, const std::vector<TrialRecord>& records);

// A table shaped like the paper's: method, success % [95 % CI], success % of the solvable
// trials, collisions/trial, outcomes, time, path, clearance, emergency activations, compute;
// then the paired comparison of every method with the first; for goal missions with a failed
// trial, the failures' closest approach to the goal and their near misses; with the seed set, the number
// of solvable trials and the guidance note under it.
std::string summary_markdown(const ExperimentSpec& spec, const std::vector<MethodSummary>& summaries);

}  // namespace saferpath::experiment
