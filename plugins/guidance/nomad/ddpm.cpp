#include "ddpm.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace saferpath::nomad {
namespace {

constexpr double kPi = 3.14159265358979323846;

double alpha_bar(double s) {
  const double c = std::cos((s + 0.008) / 1.008 * kPi / 2.0);
  return c * c;
}

}  // namespace

NoisePredictor::~NoisePredictor() = default;
GaussianSource::~GaussianSource() = default;

DdpmSchedule::DdpmSchedule(int train_steps) {
  if (train_steps < 1) throw std::invalid_argument("DDPM: train_steps must be >= 1");
  const auto n = static_cast<std::size_t>(train_steps);
  std::vector<double> betas(n), alpha_bars(n);
  double product = 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t1 = static_cast<double>(i) / static_cast<double>(n);
    const double t2 = static_cast<double>(i + 1) / static_cast<double>(n);
    betas[i] = std::min(1.0 - alpha_bar(t2) / alpha_bar(t1), 0.999);
    product *= 1.0 - betas[i];
    alpha_bars[i] = product;
  }
  coefficients_.resize(n);
  for (std::size_t t = 0; t < n; ++t) {
    StepCoefficients& c = coefficients_[t];
    c.beta = betas[t];
    c.alpha_bar = alpha_bars[t];
    const double prev = t == 0 ? 1.0 : alpha_bars[t - 1];
    const double beta_prod = 1.0 - c.alpha_bar;
    c.x0_coef = std::sqrt(prev) * c.beta / beta_prod;
    c.xt_coef = std::sqrt(1.0 - c.beta) * (1.0 - prev) / beta_prod;
    c.sigma = t == 0 ? 0.0 : std::sqrt(std::max((1.0 - prev) / beta_prod * c.beta, 1e-20));
  }
}

void SeededGaussian::fill(std::vector<float>& out) {
  for (float& v : out) v = static_cast<float>(normal_(rng_));
}

void ddpm_step(const StepCoefficients& c, const std::vector<float>& eps, const std::vector<float>& z,
               std::vector<float>& x) {
  if (eps.size() != x.size() || (c.sigma > 0.0 && z.size() != x.size()))
    throw std::invalid_argument("DDPM step: sample, noise prediction and noise differ in size");
  const double sqrt_abar = std::sqrt(c.alpha_bar), sqrt_one_minus = std::sqrt(1.0 - c.alpha_bar);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double xt = x[i];
    const double x0 = std::clamp((xt - sqrt_one_minus * eps[i]) / sqrt_abar, -1.0, 1.0);
    double next = c.x0_coef * x0 + c.xt_coef * xt;
    if (c.sigma > 0.0) next += c.sigma * z[i];
    x[i] = static_cast<float>(next);
  }
}

std::vector<float> ddpm_sample(const DdpmSchedule& schedule, NoisePredictor& predictor, std::vector<float> x_init,
                               GaussianSource& noise) {
  std::vector<float> x = std::move(x_init), eps(x.size()), z(x.size());
  for (int t = schedule.steps() - 1; t >= 0; --t) {
    predictor.predict(x, t, eps);
    if (eps.size() != x.size())
      throw std::runtime_error("DDPM: the noise network returned " + std::to_string(eps.size()) + " values for " +
                               std::to_string(x.size()));
    for (float e : eps)
      if (!std::isfinite(e)) throw std::runtime_error("DDPM: the noise network returned a non-finite value");
    const StepCoefficients& c = schedule.at(t);
    if (c.sigma > 0.0) noise.fill(z);
    ddpm_step(c, eps, z, x);
  }
  return x;
}

}  // namespace saferpath::nomad
