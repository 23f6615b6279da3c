#pragma once
// Paired comparisons of two methods over the same trials: the exact McNemar test on paired
// success, and a bootstrap confidence interval of the mean paired difference.

#include <cstdint>
#include <vector>

namespace saferpath::experiment {

// The exact (binomial) McNemar test of paired binary outcomes.
struct McNemarResult {
  int only_first = 0;    // b: trials the first method succeeded in and the second did not
  int only_second = 0;   // c: trials the second method succeeded in and the first did not
  double p_value = 1.0;  // two-sided: min(1, 2 * P[Binomial(b + c, 1/2) <= min(b, c)]); 1 when b + c = 0
};

// Exact McNemar test from the discordant counts `only_first` (b) and `only_second` (c), both >= 0.
McNemarResult mcnemar_exact(int only_first, int only_second);

// A paired mean difference with its percentile bootstrap interval.
struct PairedDifference {
  int pairs = 0;
  double mean = 0.0;              // mean of the differences
  double low = 0.0, high = 0.0;   // percentile bootstrap interval at the requested level
};

// Mean of `differences` (one per trial pair) and its percentile bootstrap interval: `resamples`
// resamples of the pairs with replacement, drawn from a generator seeded with `seed`, and the
// (1 - level)/2 and (1 + level)/2 quantiles of the resampled means (linear interpolation).
// Deterministic given the inputs. No pairs: all zero.
PairedDifference bootstrap_mean_difference(const std::vector<double>& differences, std::uint64_t seed,
                                           int resamples = 10000, double level = 0.95);

}  // namespace saferpath::experiment
