#include "saferpath/experiment/summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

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

}  // namespace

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
    std::vector<double> collisions, times, paths, clearances, emergencies;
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
  return out;
}

std::string summary_csv(const std::vector<MethodSummary>& summaries) {
  std::ostringstream out;
  out << "method,label,trials,successes,success_rate,success_ci_low,success_ci_high,solvable,solvable_successes,"
         "collisions_mean,collisions_sd,"
         "time_mean,time_sd,path_mean,clearance_mean,clearance_min,emergency_mean";
  for (std::size_t st = 0; st < kPipelineStageCount; ++st) {
    const char* n = to_string(static_cast<PipelineStage>(st));
    out << "," << n << "_p50_ms," << n << "_p99_ms";
  }
  out << "\n";
  for (const MethodSummary& s : summaries) {
    out << s.method << "," << s.label << "," << s.trials << "," << s.successes << "," << s.success_rate << ","
        << s.success_ci.low << "," << s.success_ci.high << "," << s.solvable << "," << s.solvable_successes << ","
        << s.collisions_mean << "," << s.collisions_sd << ","
        << s.time_mean << "," << s.time_sd << "," << s.path_mean << "," << s.clearance_mean << "," << s.clearance_min
        << "," << s.emergency_mean;
    for (std::size_t st = 0; st < kPipelineStageCount; ++st) out << "," << s.p50_ms[st] << "," << s.p99_ms[st];
    out << "\n";
  }
  return out.str();
}

std::string summary_markdown(const ExperimentSpec& spec, const std::vector<MethodSummary>& summaries) {
  std::ostringstream out;
  out << "## " << spec.name << "\n\n";
  if (!spec.description.empty()) out << spec.description << "\n\n";
  out << "| Method | Trials | Success % [95% CI] | Success % of solvable | Collisions / trial | Time to "
      << (spec.success == SuccessRule::kReachGoal ? "goal" : "exit") << " (s) | Path (m) | Min clearance (m) | "
      << "Emergency activations | Refine p50 / p99 (ms) | Map p50 (ms) |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const MethodSummary& s : summaries) {
    const std::size_t refine = static_cast<std::size_t>(PipelineStage::kRefiner);
    const std::size_t map = static_cast<std::size_t>(PipelineStage::kMapper);
    out << "| " << s.label << " | " << s.trials << " | "
        << fmt("%.0f [%.0f, %.0f]", 100 * s.success_rate, 100 * s.success_ci.low, 100 * s.success_ci.high) << " | "
        << (s.solvable ? fmt("%.0f", 100.0 * s.solvable_successes / s.solvable) : std::string("–")) << " | "
        << fmt("%.2f ± %.2f", s.collisions_mean, s.collisions_sd) << " | "
        << (s.successes ? fmt("%.1f ± %.1f", s.time_mean, s.time_sd) : std::string("–")) << " | "
        << fmt("%.1f", s.path_mean) << " | " << fmt("%.2f (min %.2f)", s.clearance_mean, s.clearance_min) << " | "
        << fmt("%.1f", s.emergency_mean) << " | " << fmt("%.2f / %.2f", s.p50_ms[refine], s.p99_ms[refine]) << " | "
        << fmt("%.2f", s.p50_ms[map]) << " |\n";
  }
  if (!summaries.empty())
    out << "\nSolvable: " << summaries.front().solvable << " of " << summaries.front().trials
        << " trials have a collision-free way to success for the robot (2 cm grid over the whole world, "
           "unseen obstacles included).\n";
  out << "\nGuidance: " << spec.guidance_note << "\n";
  return out.str();
}

}  // namespace saferpath::experiment
