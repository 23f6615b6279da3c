#include "saferpath/experiment/paired_statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

namespace saferpath::experiment {
namespace {

// ln C(n, k) through lgamma: exact enough for any trial count (relative error ~1e-15 in the sum).
double log_binomial(int n, int k) { return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0); }

// Quantile q in [0, 1] of sorted values, linear interpolation between order statistics.
double quantile_sorted(const std::vector<double>& sorted, double q) {
  const double at = q * static_cast<double>(sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(at));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double f = at - static_cast<double>(below);
  return sorted[below] + f * (sorted[above] - sorted[below]);
}

}  // namespace

McNemarResult mcnemar_exact(int only_first, int only_second) {
  if (only_first < 0 || only_second < 0) throw std::invalid_argument("mcnemar_exact: negative count");
  McNemarResult r;
  r.only_first = only_first;
  r.only_second = only_second;
  const int n = only_first + only_second;
  if (n == 0) return r;
  const int k = std::min(only_first, only_second);
  double tail = 0.0;  // P[X <= k], X ~ Binomial(n, 1/2)
  for (int i = 0; i <= k; ++i) tail += std::exp(log_binomial(n, i) - n * std::log(2.0));
  r.p_value = std::min(1.0, 2.0 * tail);
  return r;
}

PairedDifference bootstrap_mean_difference(const std::vector<double>& differences, std::uint64_t seed, int resamples,
                                           double level) {
  if (resamples < 1 || !(level > 0.0 && level < 1.0))
    throw std::invalid_argument("bootstrap_mean_difference: resamples >= 1 and level in (0, 1)");
  PairedDifference r;
  r.pairs = static_cast<int>(differences.size());
  if (differences.empty()) return r;
  const double n = static_cast<double>(differences.size());
  r.mean = std::accumulate(differences.begin(), differences.end(), 0.0) / n;
  // Indices drawn as floor(u * n) from the generator's 53-bit uniform numbers: the same
  // resamples on every platform (std::uniform_int_distribution is implementation-defined).
  std::mt19937_64 rng(seed);
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (double& mean : means) {
    double sum = 0.0;
    for (std::size_t i = 0; i < differences.size(); ++i) {
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
      sum += differences[std::min(differences.size() - 1, static_cast<std::size_t>(u * n))];
    }
    mean = sum / n;
  }
  std::sort(means.begin(), means.end());
  r.low = quantile_sorted(means, 0.5 * (1.0 - level));
  r.high = quantile_sorted(means, 0.5 * (1.0 + level));
  return r;
}

}  // namespace saferpath::experiment
