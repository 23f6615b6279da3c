#pragma once
// Episodes of a simulated imperfection of the route guidance (training data: detours, turns
// away): they start at random (a Poisson process of `rate` per second of driving), last
// `duration` seconds each, and have a signed magnitude drawn per episode, |value| uniform in
// [magnitude/2, magnitude] with a random sign.

#include <cmath>
#include <cstdint>
#include <random>

namespace saferpath::route {

class ImperfectionEpisodes {
 public:
  ImperfectionEpisodes(double rate, double duration, double magnitude)
      : rate_(rate), duration_(duration), magnitude_(magnitude) {}

  // Starts over with the random stream `seed`.
  void reset(std::uint64_t seed) {
    rng_.seed(seed);
    left_ = 0.0;
    value_ = 0.0;
  }

  // The value of the episode in progress (0 between episodes), advanced by `step` seconds.
  double step(double step) {
    if (rate_ <= 0.0) return 0.0;
    if (left_ > 0.0) {
      left_ -= step;
      if (left_ > 1e-9) return value_;
      left_ = 0.0;
      return 0.0;
    }
    if (uniform_(rng_) < 1.0 - std::exp(-rate_ * step)) {
      left_ = duration_;
      const double size = magnitude_ * (0.5 + 0.5 * uniform_(rng_));
      value_ = uniform_(rng_) < 0.5 ? -size : size;
      return value_;
    }
    return 0.0;
  }

 private:
  double rate_, duration_, magnitude_;
  double left_ = 0.0, value_ = 0.0;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

}  // namespace saferpath::route
