#pragma once
// A scalar Ornstein–Uhlenbeck process sampled exactly at arbitrary time steps.

#include <cmath>
#include <random>

namespace saferpath {

// Stationary zero-mean Gaussian process with standard deviation `sigma` and correlation time
// `tau`: corr(x(t), x(t + dt)) = exp(-dt / tau). The first value is drawn from the stationary
// distribution. sigma = 0 gives 0 forever (and draws no random numbers).
class OrnsteinUhlenbeck {
 public:
  OrnsteinUhlenbeck(double sigma, double tau) : sigma_(sigma), tau_(tau) {}

  // Advances by `dt` seconds (> 0) and returns the new value.
  template <class Rng>
  double step(double dt, Rng& rng) {
    if (sigma_ <= 0.0) return value_ = 0.0;
    if (!started_) {
      started_ = true;
      return value_ = sigma_ * normal_(rng);
    }
    const double a = std::exp(-dt / tau_);
    return value_ = a * value_ + sigma_ * std::sqrt(1.0 - a * a) * normal_(rng);
  }

  double value() const { return value_; }
  void reset() {
    value_ = 0.0;
    started_ = false;
    normal_.reset();
  }

 private:
  double sigma_, tau_;
  double value_ = 0.0;
  bool started_ = false;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace saferpath
