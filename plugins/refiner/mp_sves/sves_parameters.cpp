#include "sves_parameters.h"

#include "objective_parameters.h"

namespace saferpath::refiner {

const BoundParameters<SvesSettings>& sves_parameters() {
  using S = SvesSettings;
  static const BoundParameters<S> bound = [] {
    BoundParameters<S> b;
    b.bind("particles", &S::particles, 4, "P: search distributions (particles)").range(1, 64);
    b.bind("samples", &S::samples, 32, "m: samples per particle per iteration").range(2, 10000);
    b.bind("iterations", &S::iterations, 10, "N: iterations per frame").range(1, 1000);
    b.bind("step", &S::step, 0.7, "eta: step size of the mean and covariance updates").greater_than(0).at_most(2);
    b.bind("kernel_weight", &S::kernel_weight, 0.2,
           "gamma: weight of the Stein (RBF kernel) repulsion between particle means")
        .at_least(0);
    b.bind("bandwidth", &S::bandwidth, 0.0, "sigma of the RBF kernel; 0 = median heuristic").at_least(0);
    b.bind_enum("temperature", &S::adaptive_temperature, "adaptive", {{"adaptive", true}, {"fixed", false}},
                "Softmax temperature: adaptive = max(min_temperature, range(J) / temperature_divisor), or fixed");
    b.bind("temperature_value", &S::temperature_value, 1.0, "The fixed temperature (paper: 1)").greater_than(0);
    b.bind("min_temperature", &S::min_temperature, 0.02, "Lower bound of the adaptive temperature").greater_than(0);
    b.bind("temperature_divisor", &S::temperature_divisor, 10.0,
           "Divisor of the cost range in the adaptive temperature")
        .greater_than(0);
    b.bind("initial_std", &S::initial_std, 0.2, "Initial standard deviation of w_x and w_y (official SIGMA_XY)")
        .greater_than(0);
    b.bind("initial_spread", &S::initial_spread, 0.3, "Distance of particles 2..P from the start on a circle")
        .at_least(0);
    b.bind("min_variance", &S::min_variance, 1e-6, "Lower bound of the covariance eigenvalues").greater_than(0);
    b.bind("max_variance", &S::max_variance, 1.0, "Upper bound of the covariance eigenvalues").greater_than(0);
    b.bind_enum("best_over", &S::best_over_all_iterations, "all_iterations",
                {{"all_iterations", true}, {"last_iteration", false}},
                "Which samples the best feasible one is chosen from (official: last_iteration)");
    b.bind("evaluate_means", &S::evaluate_means, true,
           "Also evaluate each particle's starting mean (W = I when not warm-started)");
    b.schema().add_bool("warm_start", true, "Start from the previous frame's solution (official: false)");
    b.schema().add_bool("verify", true, "Accept a solution only if an independent dense tube check passes");
    b.bind("verify_candidates", &S::verify_candidates, 8, "Best feasible candidates tried in order by the check")
        .range(1, 1000);
    b.schema().add_check([](const Parameters& p) {
      if (p.get_double("min_variance") >= p.get_double("max_variance"))
        p.fail("min_variance", "must be below max_variance");
    });
    return b;
  }();
  return bound;
}

SvesSettings sves_settings(const Parameters& p) {
  SvesSettings s = sves_parameters().read(p);
  const std::vector<double>& b = p.get_doubles("scale_bounds");
  s.lower = {b[0], b[2]};
  s.upper = {b[1], b[3]};
  return s;
}

SvesSettings sves_defaults() {
  ParameterSchema schema = sves_parameters().schema();
  schema.append(scaling_objective_parameters().schema());
  return sves_settings(default_parameters(schema));
}

}  // namespace saferpath::refiner
