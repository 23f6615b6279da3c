#include "saferpath/experiment/summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <numeric>
#include <map>
#include <sstream>

#include "saferpath/experiment/goal_approach.h"
#include "saferpath/random.h"

namespace saferpath::experiment {
namespace {

void mean_sd(const std::vector<double>& v, double& mean, double& sd) {
  mean = sd = 0.0;
  if (v.empty()) return;
  mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  if (v.size() < 2) return;
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, format, a, b, c);
  return buffer;
}

// A CSV field, quoted (RFC 4180) when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// Whether the closest approach to a goal means something: a goal mission.
bool goal_mission(const ExperimentSpec& spec) { return spec.has_goal && spec.success == SuccessRule::kReachGoal; }

}  // namespace

std::string trials_csv(const ExperimentSpec& spec, const std::vector<TrialRecord>& records) {
  std::ostringstream out;
  out << std::setprecision(10)
      << "trial,method,outcome,success,time_s,path_length_m,collisions,min_clearance_m,final_x_m,final_y_m,"
         "final_yaw_rad,emergency_activations,failed_frames,solvable,seed,closest_to_goal_m\n";
  for (const TrialRecord& r : records) {
    out << r.trial << ',' << csv_field(r.method) << ',' << r.outcome << ',' << (r.success ? 1 : 0) << ',' << r.time
        << ',' << r.path_length << ',' << r.collisions << ',' << r.min_clearance << ',' << r.final_pose.x << ','
        << r.final_pose.y << ',' << r.final_pose.theta << ',' << r.emergency_activations << ',' << r.failed_frames
        << ',' << (r.solvable ? 1 : 0) << ',' << r.seed << ',';
    if (goal_mission(spec)) out << closest_approach(r.path, spec.goal);
    out << '\n';
  }
  return out.str();
}

double near_miss_radius(const ExperimentSpec& spec) { return 2.0 * spec.goal_tolerance; }

Interval wilson_interval(int successes, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double p = static_cast<double>(successes) / n, z2 = z * z, nn = n;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn)) / (1 + z2 / nn);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::vector<MethodSummary> summarize(const ExperimentSpec& spec, const std::vector<TrialRecord>& records,
                                     const std::vector<TrialTimings>& timings) {
  std::vector<MethodSummary> out;
  for (const MethodSpec& m : spec.methods) {
    MethodSummary s;
    s.method = m.name;
    s.label = m.label;
    std::vector<double> collisions, times, paths, clearances, emergencies, failed_closest;
    for (const TrialRecord& r : records) {
      if (r.method != m.name) continue;
      ++s.trials;
      s.successes += r.success ? 1 : 0;
      s.solvable += r.solvable ? 1 : 0;
      s.solvable_successes += r.solvable && r.success ? 1 : 0;
      collisions.push_back(r.collisions);
      if (r.success) times.push_back(r.time);
      paths.push_back(r.path_length);
      clearances.push_back(r.min_clearance);
      emergencies.push_back(r.emergency_activations);
      ++s.outcomes[static_cast<std::size_t>(outcome_from_name(r.outcome))];
      if (goal_mission(spec) && !r.success) failed_closest.push_back(closest_approach(r.path, spec.goal));
    }
    s.failed = static_cast<int>(failed_closest.size());
    if (!failed_closest.empty()) {
      s.near_misses = static_cast<int>(std::count_if(failed_closest.begin(), failed_closest.end(),
                                                     [&](double d) { return d <= near_miss_radius(spec); }));
      s.failed_closest_median = median(failed_closest);
      s.failed_closest_min = *std::min_element(failed_closest.begin(), failed_closest.end());
      s.failed_closest_max = *std::max_element(failed_closest.begin(), failed_closest.end());
    }
    s.success_rate = s.trials ? static_cast<double>(s.successes) / s.trials : 0.0;
    s.success_ci = wilson_interval(s.successes, s.trials);
    mean_sd(collisions, s.collisions_mean, s.collisions_sd);
    mean_sd(times, s.time_mean, s.time_sd);
    double unused = 0.0;
    mean_sd(paths, s.path_mean, unused);
    mean_sd(clearances, s.clearance_mean, unused);
    mean_sd(emergencies, s.emergency_mean, unused);
    s.clearance_min = clearances.empty() ? 0.0 : *std::min_element(clearances.begin(), clearances.end());
    for (std::size_t st = 0; st < kPipelineStageCount; ++st) {
      std::vector<double> p50;
      double p99 = 0.0;
      for (const TrialTimings& t : timings) {
        if (t.method != m.name || t.count[st] == 0) continue;
        p50.push_back(t.p50[st]);
        p99 = std::max(p99, t.p99[st]);
      }
      s.p50_ms[st] = 1e3 * median(p50);
      s.p99_ms[st] = 1e3 * p99;
    }
    out.push_back(s);
  }
  // Paired against the first method: trial index -> its record.
  if (out.size() > 1) {
    std::map<int, const TrialRecord*> reference;
    for (const TrialRecord& r : records)
      if (r.method == out.front().method) reference[r.trial] = &r;
    for (std::size_t i = 1; i < out.size(); ++i) {
      MethodSummary& s = out[i];
      int only_reference = 0, only_this = 0;
      std::vector<double> differences;
      for (const TrialRecord& r : records) {
        if (r.method != s.method) continue;
        const auto ref = reference.find(r.trial);
        if (ref == reference.end()) continue;
        only_reference += ref->second->success && !r.success ? 1 : 0;
        only_this += r.success && !ref->second->success ? 1 : 0;
        differences.push_back(static_cast<double>(r.collisions - ref->second->collisions));
      }
      s.paired = !differences.empty();
      s.success_test = mcnemar_exact(only_reference, only_this);
      s.collision_difference = bootstrap_mean_difference(differences, derive_seed(spec.seed, "bootstrap/" + s.method));
    }
  }
  return out;
}

std::string summary_csv(const std::vector<MethodSummary>& summaries) {
  std::ostringstream out;
  out << "method,label,trials,successes,success_rate,success_ci_low,success_ci_high,solvable,solvable_successes,"
         "collisions_mean,collisions_sd,"
         "time_mean,time_sd,path_mean,clearance_mean,clearance_min,emergency_mean,failed,near_misses,"
         "failed_closest_median,failed_closest_min,failed_closest_max";
  for (std::size_t o = 0; o < kOutcomeCount; ++o) out << ",outcome_" << outcome_name(static_cast<Outcome>(o));
  out << ",paired_trials,mcnemar_only_reference,mcnemar_only_method,mcnemar_p,collision_difference_mean,"
         "collision_difference_ci_low,collision_difference_ci_high";
  for (std::size_t st = 0; st < kPipelineStageCount; ++st) {
    const char* n = to_string(static_cast<PipelineStage>(st));
    out << "," << n << "_p50_ms," << n << "_p99_ms";
  }
  out << "\n";
  for (const MethodSummary& s : summaries) {
    out << csv_field(s.method) << "," << csv_field(s.label) << "," << s.trials << "," << s.successes << "," << s.success_rate << ","
        << s.success_ci.low << "," << s.success_ci.high << "," << s.solvable << "," << s.solvable_successes << ","
        << s.collisions_mean << "," << s.collisions_sd << ","
        << s.time_mean << "," << s.time_sd << "," << s.path_mean << "," << s.clearance_mean << "," << s.clearance_min
        << "," << s.emergency_mean << "," << s.failed << "," << s.near_misses << "," << s.failed_closest_median << ","
        << s.failed_closest_min << "," << s.failed_closest_max;
    for (int n : s.outcomes) out << "," << n;
    if (s.paired)
      out << "," << s.collision_difference.pairs << "," << s.success_test.only_first << ","
          << s.success_test.only_second << "," << s.success_test.p_value << "," << s.collision_difference.mean << ","
          << s.collision_difference.low << "," << s.collision_difference.high;
    else
      out << ",,,,,,,";
    for (std::size_t st = 0; st < kPipelineStageCount; ++st) out << "," << s.p50_ms[st] << "," << s.p99_ms[st];
    out << "\n";
  }
  return out.str();
}

std::string summary_markdown(const ExperimentSpec& spec, const std::vector<MethodSummary>& summaries) {
  std::ostringstream out;
  out << "## " << spec.name << "\n\n";
  if (!spec.description.empty()) out << spec.description << "\n\n";
  out << "| Method | Trials | Success % [95% CI] | Success % of solvable | Collisions / trial | "
      << "Success / collision / stuck / timeout | Time to "
      << (spec.success == SuccessRule::kReachGoal ? "goal" : "exit") << " (s) | Path (m) | Min clearance (m) | "
      << "Emergency activations | Guidance p50 (ms) | Refine p50 / p99 (ms) | Map p50 (ms) |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const MethodSummary& s : summaries) {
    const std::size_t refine = static_cast<std::size_t>(PipelineStage::kRefiner);
    const std::size_t map = static_cast<std::size_t>(PipelineStage::kMapper);
    const std::size_t guidance = static_cast<std::size_t>(PipelineStage::kGuidance);
    out << "| " << s.label << " | " << s.trials << " | "
        << fmt("%.0f [%.0f, %.0f]", 100 * s.success_rate, 100 * s.success_ci.low, 100 * s.success_ci.high) << " | "
        << (s.solvable ? fmt("%.0f", 100.0 * s.solvable_successes / s.solvable) : std::string("–")) << " | "
        << fmt("%.2f ± %.2f", s.collisions_mean, s.collisions_sd) << " | " << s.outcomes[0] << " / "
        << s.outcomes[1] << " / " << s.outcomes[2] << " / " << s.outcomes[3] << " | "
        << (s.successes ? fmt("%.1f ± %.1f", s.time_mean, s.time_sd) : std::string("–")) << " | "
        << fmt("%.1f", s.path_mean) << " | " << fmt("%.2f (min %.2f)", s.clearance_mean, s.clearance_min) << " | "
        << fmt("%.1f", s.emergency_mean) << " | " << fmt("%.2f", s.p50_ms[guidance]) << " | "
        << fmt("%.2f / %.2f", s.p50_ms[refine], s.p99_ms[refine]) << " | "
        << fmt("%.2f", s.p50_ms[map]) << " |\n";
  }
  bool any_paired = false;
  for (const MethodSummary& s : summaries) any_paired = any_paired || s.paired;
  if (any_paired) {
    out << "\nPaired against " << summaries.front().label
        << " (same trials): exact McNemar test on success (b = trials only it succeeded in, c = only this "
           "method), and this method's collisions per trial minus its, mean with a seeded 95 % bootstrap "
           "interval.\n\n";
    out << "| Method | Pairs | b / c | McNemar p | Δ collisions / trial [95% CI] |\n|---|---|---|---|---|\n";
    for (const MethodSummary& s : summaries) {
      if (!s.paired) continue;
      out << "| " << s.label << " | " << s.collision_difference.pairs << " | " << s.success_test.only_first << " / "
          << s.success_test.only_second << " | "
          << (s.success_test.p_value < 0.001 ? std::string("< 0.001") : fmt("%.3f", s.success_test.p_value)) << " | "
          << fmt("%+.2f [%+.2f, %+.2f]", s.collision_difference.mean, s.collision_difference.low,
                 s.collision_difference.high)
          << " |\n";
    }
  }
  bool any_failed = false;
  for (const MethodSummary& s : summaries) any_failed = any_failed || s.failed > 0;
  if (goal_mission(spec) && any_failed) {
    out << "\nHow close the failed trials came to the goal: the closest approach to it of the recorded path "
           "(one position per camera frame, joined by straight segments); a near miss came within "
        << fmt("%.2f", near_miss_radius(spec)) << " m (twice the goal tolerance).\n\n";
    out << "| Method | Failed | Closest approach, median [min, max] (m) | Near misses |\n|---|---|---|---|\n";
    for (const MethodSummary& s : summaries) {
      if (s.failed == 0) continue;
      out << "| " << s.label << " | " << s.failed << " | "
          << fmt("%.2f [%.2f, %.2f]", s.failed_closest_median, s.failed_closest_min, s.failed_closest_max) << " | "
          << s.near_misses << " |\n";
    }
  }
  out << "\nSeeds: " << to_string(spec.seed_set) << " (base " << spec.seed << ")"
      << (spec.seed_set == SeedSet::kTuning ? " — tuning trials, not for reporting" : "") << ".\n";
  if (!summaries.empty())
    out << "\nSolvable: " << summaries.front().solvable << " of " << summaries.front().trials
        << " trials have a collision-free way to success for the robot (2 cm grid over the whole world, "
           "unseen obstacles included).\n";
  out << "\nGuidance: " << spec.guidance_note << "\n";
  if (!spec.overrides.empty()) {
    out << "\nOverrides applied to the experiment file:";
    for (const std::string& o : spec.overrides) out << " `--set " << o << "`";
    out << "\n";
  }
  return out.str();
}

}  // namespace saferpath::experiment
