#pragma once
// The DDPM sampler NoMaD runs at deployment: diffusers 0.11.1 DDPMScheduler with
// num_train_timesteps = 10, beta_schedule squaredcos_cap_v2, clip_sample, epsilon prediction,
// fixed_small variance, and 10 inference steps t = 9 ... 0 (docs/official-code.md §G.5; docs/algorithms.md).

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace saferpath::nomad {

// The per-step constants of one timestep t.
struct StepCoefficients {
  double beta = 0.0;       // beta_t
  double alpha_bar = 0.0;  // alpha-bar_t = prod_{i<=t} (1 - beta_i)
  double x0_coef = 0.0;    // sqrt(alpha-bar_{t-1}) beta_t / (1 - alpha-bar_t), alpha-bar_{-1} = 1
  double xt_coef = 0.0;    // sqrt(alpha_t) (1 - alpha-bar_{t-1}) / (1 - alpha-bar_t)
  double sigma = 0.0;      // sqrt(max((1 - alpha-bar_{t-1}) / (1 - alpha-bar_t) beta_t, 1e-20)); 0 at t = 0
};

// The squaredcos_cap_v2 schedule: beta_i = min(1 - abar(i+1/T) / abar(i/T), 0.999) with
// abar(s) = cos^2((s + 0.008) / 1.008 * pi / 2), computed in double precision.
class DdpmSchedule {
 public:
  // `train_steps` T >= 1 (NoMaD: 10); inference runs every timestep T-1 ... 0.
  explicit DdpmSchedule(int train_steps = 10);
  int steps() const { return static_cast<int>(coefficients_.size()); }
  // Throws std::out_of_range unless 0 <= t < steps().
  const StepCoefficients& at(int t) const { return coefficients_.at(static_cast<std::size_t>(t)); }

 private:
  std::vector<StepCoefficients> coefficients_;
};

// The noise-prediction network epsilon(x_t, t) over a batch of samples.
class NoisePredictor {
 public:
  virtual ~NoisePredictor();
  // Writes the predicted noise for `sample` (flattened, row-major) at timestep t to `noise`
  // (same size). May throw std::exception.
  virtual void predict(const std::vector<float>& sample, int timestep, std::vector<float>& noise) = 0;
};

// Standard normal variates for the initial sample and each step's noise.
class GaussianSource {
 public:
  virtual ~GaussianSource();
  // Fills every element of `out` with an independent N(0, 1) draw.
  virtual void fill(std::vector<float>& out) = 0;
};

// N(0, 1) from std::mt19937_64 seeded with `seed` (std::normal_distribution<double>).
class SeededGaussian final : public GaussianSource {
 public:
  explicit SeededGaussian(std::uint64_t seed) : rng_(seed) {}
  void fill(std::vector<float>& out) override;

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

// One reverse step from x_t (in place): x0 = clip((x - sqrt(1 - abar) eps) / sqrt(abar), -1, 1);
// x <- x0_coef x0 + xt_coef x + sigma z. `z` is ignored (may be empty) when sigma = 0.
void ddpm_step(const StepCoefficients& c, const std::vector<float>& eps, const std::vector<float>& z,
               std::vector<float>& x);

// The full reverse process: x_{T-1} = `x_init`, then for t = T-1 ... 0 one ddpm_step with
// eps = predictor(x_t, t) and, for t > 0, z drawn from `noise` (one fill per step, in the order
// t = T-1 ... 1). Returns x_{-1}, the sample. Throws what the predictor throws, or
// std::runtime_error when it returns the wrong size or non-finite values.
std::vector<float> ddpm_sample(const DdpmSchedule& schedule, NoisePredictor& predictor, std::vector<float> x_init,
                               GaussianSource& noise);

}  // namespace saferpath::nomad
