#include "sves_optimizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace saferpath::refiner {

SvesOptimizer::SvesOptimizer(const SvesSettings& settings, std::uint64_t seed) : settings_(settings), rng_(seed) {}

std::vector<double> SvesOptimizer::softmax_weights(const std::vector<double>& costs, double lambda) {
  std::vector<double> w(costs.size(), 0.0);
  if (costs.empty()) return w;
  double lowest = std::numeric_limits<double>::infinity();
  for (double c : costs)
    if (std::isfinite(c)) lowest = std::min(lowest, c);
  if (!std::isfinite(lowest)) {  // nothing finite: no preference
    std::fill(w.begin(), w.end(), 1.0 / static_cast<double>(costs.size()));
    return w;
  }
  double total = 0.0;
  for (std::size_t i = 0; i < costs.size(); ++i) {
    // exp of a non-positive number: at most 1, and exactly 1 for the best sample, so the sum
    // is >= 1 and the division is safe. Non-finite costs get weight 0.
    w[i] = std::isfinite(costs[i]) ? std::exp(-(costs[i] - lowest) / lambda) : 0.0;
    total += w[i];
  }
  for (double& x : w) x /= total;
  return w;
}

double SvesOptimizer::temperature_for(const std::vector<double>& costs) const {
  if (!settings_.adaptive_temperature) return settings_.temperature_value;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double c : costs) {
    if (!std::isfinite(c)) continue;
    lo = std::min(lo, c);
    hi = std::max(hi, c);
  }
  const double range = hi > lo ? hi - lo : 0.0;
  return std::max(settings_.min_temperature, range / settings_.temperature_divisor);
}

double SvesOptimizer::median_bandwidth(const std::vector<SvesParticle>& particles) {
  std::vector<double> d2;
  for (std::size_t p = 0; p < particles.size(); ++p)
    for (std::size_t q = p + 1; q < particles.size(); ++q) d2.push_back((particles[p].mean - particles[q].mean).squaredNorm());
  if (d2.empty()) return 1.0;
  std::nth_element(d2.begin(), d2.begin() + static_cast<long>(d2.size() / 2), d2.end());
  const double median = d2[d2.size() / 2];
  const double sigma2 = median / (2.0 * std::log(static_cast<double>(particles.size()) + 1.0));
  return std::sqrt(std::max(sigma2, 1e-8));
}

Eigen::Vector2d SvesOptimizer::repulsion(const std::vector<SvesParticle>& particles, std::size_t p, double sigma) {
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  const double s2 = sigma * sigma;
  for (std::size_t q = 0; q < particles.size(); ++q) {
    if (q == p) continue;  // its own term is zero: the kernel's gradient vanishes at d = 0
    const Eigen::Vector2d d = particles[p].mean - particles[q].mean;
    g += d / s2 * std::exp(-d.squaredNorm() / (2.0 * s2));
  }
  // SVGD's average over the P particles (q = p included), so the push does not grow with P.
  return g / static_cast<double>(particles.size());
}

Eigen::Matrix2d SvesOptimizer::repair_covariance(const Eigen::Matrix2d& c) const {
  const Eigen::Matrix2d symmetric = 0.5 * (c + c.transpose());
  if (!symmetric.allFinite()) return settings_.initial_std * settings_.initial_std * Eigen::Matrix2d::Identity();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(symmetric);
  Eigen::Vector2d values = eig.eigenvalues();
  for (int i = 0; i < 2; ++i) values[i] = std::clamp(values[i], settings_.min_variance, settings_.max_variance);
  return eig.eigenvectors() * values.asDiagonal() * eig.eigenvectors().transpose();
}

void SvesOptimizer::update(SvesParticle& particle, const Eigen::Vector2d* samples, const std::vector<double>& weights,
                           const Eigen::Vector2d& repulsion) const {
  const double m = static_cast<double>(weights.size());
  Eigen::Vector2d mean_step = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov_step = Eigen::Matrix2d::Zero();
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const Eigen::Vector2d d = samples[i] - particle.mean;
    mean_step += weights[i] * d;
    cov_step += (weights[i] - 1.0 / m) * d * d.transpose();
  }
  particle.mean += settings_.step * (mean_step + settings_.kernel_weight * repulsion);
  particle.mean = particle.mean.cwiseMax(settings_.lower).cwiseMin(settings_.upper);
  particle.covariance = repair_covariance(particle.covariance + settings_.step * cov_step);
}

SvesResult SvesOptimizer::minimize(const Objective& objective, const Eigen::Vector2d& start) {
  return minimize_batch(
      [&](const Eigen::Vector2d* w, std::size_t count, SvesEvaluation* out) {
        for (std::size_t i = 0; i < count; ++i) out[i] = objective(w[i]);
      },
      start);
}

SvesResult SvesOptimizer::minimize_batch(const BatchObjective& objective, const Eigen::Vector2d& start) {
  const SvesSettings& s = settings_;
  const std::size_t P = static_cast<std::size_t>(std::max(1, s.particles));
  const std::size_t m = static_cast<std::size_t>(std::max(2, s.samples));
  SvesResult result;
  result.particles.resize(P);
  const Eigen::Vector2d clamped_start = start.cwiseMax(s.lower).cwiseMin(s.upper);
  for (std::size_t p = 0; p < P; ++p) {
    Eigen::Vector2d offset = Eigen::Vector2d::Zero();
    if (p > 0) {  // the others on a circle around the start, deterministically
      const double angle = 2.0 * M_PI * static_cast<double>(p - 1) / static_cast<double>(P - 1);
      offset = s.initial_spread * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    }
    result.particles[p].mean = (clamped_start + offset).cwiseMax(s.lower).cwiseMin(s.upper);
    result.particles[p].covariance = s.initial_std * s.initial_std * Eigen::Matrix2d::Identity();
  }

  double best_cost = std::numeric_limits<double>::infinity();
  double best_any_cost = std::numeric_limits<double>::infinity();
  Eigen::Vector2d best_any = clamped_start;
  std::vector<SvesCandidate>& kept = result.feasible_candidates;
  const auto consider = [&](const Eigen::Vector2d& w, const SvesEvaluation& e, bool eligible) {
    if (std::isfinite(e.cost) && e.cost < best_any_cost) {
      best_any_cost = e.cost;
      best_any = w;
    }
    if (!eligible || !e.feasible || !std::isfinite(e.cost)) return;
    best_cost = std::min(best_cost, e.cost);
    const auto at = std::lower_bound(kept.begin(), kept.end(), e.cost,
                                     [](const SvesCandidate& c, double cost) { return c.cost < cost; });
    if (static_cast<int>(at - kept.begin()) < s.verify_candidates) kept.insert(at, {w, e.cost});
    if (static_cast<int>(kept.size()) > s.verify_candidates) kept.pop_back();
  };

  std::vector<Eigen::Vector2d> batch(P * m);
  std::vector<SvesEvaluation> evaluations(P * m);
  if (s.evaluate_means) {
    for (std::size_t p = 0; p < P; ++p) batch[p] = result.particles[p].mean;
    objective(batch.data(), P, evaluations.data());
    result.evaluations += static_cast<std::int64_t>(P);
    for (std::size_t p = 0; p < P; ++p) consider(batch[p], evaluations[p], s.best_over_all_iterations || s.iterations == 0);
  }

  std::vector<std::vector<double>> costs(P, std::vector<double>(m));
  for (int n = 0; n < s.iterations; ++n) {
    const bool last = n + 1 == s.iterations;
    const bool eligible = s.best_over_all_iterations || last;
    // Every particle's samples (the generator draws them in the same order as one at a time),
    // one batch evaluation, then the candidates in sample order.
    for (std::size_t p = 0; p < P; ++p) {
      const Eigen::LLT<Eigen::Matrix2d> llt(result.particles[p].covariance);
      const Eigen::Matrix2d L = llt.matrixL();
      for (std::size_t i = 0; i < m; ++i) {
        const Eigen::Vector2d eps(normal_(rng_), normal_(rng_));
        batch[p * m + i] = (result.particles[p].mean + L * eps).cwiseMax(s.lower).cwiseMin(s.upper);
      }
    }
    objective(batch.data(), P * m, evaluations.data());
    result.evaluations += static_cast<std::int64_t>(P * m);
    for (std::size_t p = 0; p < P; ++p) {
      for (std::size_t i = 0; i < m; ++i) {
        const SvesEvaluation& e = evaluations[p * m + i];
        costs[p][i] = e.cost;
        consider(batch[p * m + i], e, eligible);
      }
    }
    // All particles move with the repulsion of the means of this iteration (Jacobi style), so
    // the result does not depend on the order particles are processed in.
    const double sigma = s.bandwidth > 0 ? s.bandwidth : median_bandwidth(result.particles);
    std::vector<Eigen::Vector2d> push(P, Eigen::Vector2d::Zero());
    // Preconditioned by the particle's covariance, as its cost-driven step is (the weighted
    // sample mean estimates C_p times the gradient of the smoothed log-target), so both are in
    // units of W and the push fades as the particle's search distribution contracts.
    if (s.kernel_weight != 0.0 && P > 1)
      for (std::size_t p = 0; p < P; ++p) push[p] = result.particles[p].covariance * repulsion(result.particles, p, sigma);
    for (std::size_t p = 0; p < P; ++p)
      update(result.particles[p], &batch[p * m], softmax_weights(costs[p], temperature_for(costs[p])), push[p]);
    ++result.iterations;
  }

  result.feasible = !kept.empty();
  result.best = result.feasible ? kept.front().w : best_any;
  result.cost = result.feasible ? kept.front().cost : best_any_cost;
  return result;
}

}  // namespace saferpath::refiner
