#pragma once
// Stein variational evolution strategy over a 2-D decision variable (the paper's Algorithm 1,
// MP-SVES), independent of what the decision variable means.
//
// P particles, each a Gaussian search distribution N(mu_p, C_p = L_p L_p^T). Per iteration and
// particle: m samples W = mu + L eps (eps ~ N(0, I)), clamped to the box bounds; costs J;
// softmax weights w_i = exp(-(J_i - min J) / lambda) / sum (shifted: never overflows, never NaN);
//   mu_p += eta * (sum_i w_i (W_i - mu_p) + gamma * C_p g_p)
//   C_p  += eta * sum_i (w_i - 1/m) (W_i - mu_p)(W_i - mu_p)^T     (rank-mu update with baseline)
// with the Stein repulsion g_p = (1/P) sum_q (mu_p - mu_q) / sigma^2 * k(mu_p, mu_q) (SVGD's
// average over the particles), the RBF kernel k = exp(-|mu_p - mu_q|^2 / (2 sigma^2)) and, by
// default, SVGD's median bandwidth. The repulsion is preconditioned by C_p as the cost-driven
// step is (sum_i w_i (W_i - mu_p) estimates C_p times the gradient of the smoothed log-target),
// so the two are in the same units and the push fades as the search contracts; C_p is then
// made symmetric positive definite
// with its eigenvalues clamped to [min_variance, max_variance]. The best feasible sample
// (over the last iteration, or over all) is the answer.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>

namespace saferpath::refiner {

// The search's settings. No defaults here: the mp_sves schema's are the only ones
// (sves_parameters.h: sves_parameters(); sves_defaults() gives them); a value-initialised
// struct is all zeros and false.
struct SvesSettings {
  int particles{};                   // P >= 1
  int samples{};                     // m >= 2 per particle per iteration
  int iterations{};                  // N >= 1
  double step{};                     // eta
  double kernel_weight{};            // gamma (0 = independent particles)
  double bandwidth{};                // sigma; 0 = median heuristic
  bool adaptive_temperature{};       // lambda = max(min_temperature, range(J) / temperature_divisor)
  double temperature_value{};        // fixed lambda when not adaptive
  double min_temperature{};
  double temperature_divisor{};
  double initial_std{};              // initial sigma of every particle, per axis
  double initial_spread{};           // distance of particles 1..P-1 from the initial mean
  double min_variance{};
  double max_variance{};
  Eigen::Vector2d lower{0.0, 0.0};   // box bounds of the decision variable (scale_bounds)
  Eigen::Vector2d upper{0.0, 0.0};
  bool best_over_all_iterations{};   // false: only the last iteration's samples (official)
  bool evaluate_means{};             // also evaluate each particle's initial mean as a candidate
  int verify_candidates{};           // best feasible candidates kept, best first
};

// What the objective says about one candidate.
struct SvesEvaluation {
  double cost = 0.0;
  bool feasible = false;
};

struct SvesParticle {
  Eigen::Vector2d mean;
  Eigen::Matrix2d covariance;
};

struct SvesCandidate {
  Eigen::Vector2d w;
  double cost = 0.0;
};

struct SvesResult {
  bool feasible = false;
  Eigen::Vector2d best{1.0, 1.0};        // best feasible candidate, or lowest-cost one if none
  double cost = 0.0;
  std::vector<SvesCandidate> feasible_candidates;  // best first, at most verify_candidates
  std::vector<SvesParticle> particles;   // final distributions
  int iterations = 0;
  std::int64_t evaluations = 0;          // objective calls
};

// Thread-compatible: one optimisation at a time per object. Deterministic given the seed.
class SvesOptimizer {
 public:
  using Objective = std::function<SvesEvaluation(const Eigen::Vector2d&)>;
  // Evaluates w[0, count) into out[0, count) (as many Objective calls would, in one go).
  using BatchObjective = std::function<void(const Eigen::Vector2d* w, std::size_t count, SvesEvaluation* out)>;

  SvesOptimizer(const SvesSettings& settings, std::uint64_t seed);

  // Minimises `objective`, starting every particle around `start` (the warm start or (1, 1)).
  // All samples of an iteration (every particle's) go to one `objective` call; the result is
  // the one minimize() gives with the same values one at a time.
  SvesResult minimize_batch(const BatchObjective& objective, const Eigen::Vector2d& start);
  // minimize_batch() with `objective` called once per value.
  SvesResult minimize(const Objective& objective, const Eigen::Vector2d& start);

  // Re-seeds the generator (episode start).
  void reseed(std::uint64_t seed) { rng_.seed(seed); }

  const SvesSettings& settings() const { return settings_; }

  // --- The update rules, exposed for tests ---

  // Softmax weights of `costs` at temperature `lambda` with the minimum subtracted.
  static std::vector<double> softmax_weights(const std::vector<double>& costs, double lambda);
  // The temperature the settings give for these costs.
  double temperature_for(const std::vector<double>& costs) const;
  // The repulsion g_p of particle `p` from the other means, with bandwidth `sigma`, averaged
  // over the P particles as SVGD's update is.
  static Eigen::Vector2d repulsion(const std::vector<SvesParticle>& particles, std::size_t p, double sigma);
  // The median-heuristic bandwidth of the particle means (sigma^2 = median d^2 / (2 ln(P+1))).
  static double median_bandwidth(const std::vector<SvesParticle>& particles);
  // One mean and covariance update of `particle` from samples W_i (samples[0, weights.size()))
  // with weights w_i; `repulsion` is the preconditioned push C_p g_p.
  void update(SvesParticle& particle, const Eigen::Vector2d* samples, const std::vector<double>& weights,
              const Eigen::Vector2d& repulsion) const;
  // Symmetrises C and clamps its eigenvalues to [min_variance, max_variance].
  Eigen::Matrix2d repair_covariance(const Eigen::Matrix2d& c) const;

 private:
  SvesSettings settings_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace saferpath::refiner
