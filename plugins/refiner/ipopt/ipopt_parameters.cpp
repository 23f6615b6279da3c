#include "ipopt_parameters.h"

#include "objective_parameters.h"
#include "saferpath/solve_time_limit.h"

namespace saferpath::refiner {

const BoundParameters<SafetyNlpSettings>& ipopt_parameters() {
  using S = SafetyNlpSettings;
  static const BoundParameters<S> bound = [] {
    BoundParameters<S> b;
    bind_safety_terms(b, "NLP");
    b.bind("control_weight", &S::control_weight, 0.01, "Weight of |u|^2 (keeps the problem well posed)").at_least(0);
    ParameterSchema& s = b.schema();
    s.add_int("max_iterations", 100, "Ipopt iteration limit per solve").range(1, 100000);
    add_solve_time_parameter(s, 1.0);
    s.add_double("tolerance", 1e-4, "Ipopt convergence tolerance").greater_than(0);
    s.add_bool("warm_start", true, "Start from the previous solution shifted by one step");
    s.add_enum("start", "both", {"guidance", "stop", "both"},
               "Cold start (no warm start): the controls that reproduce the guidance, standing still (v = 0: "
               "feasible whenever the robot's own floor is), or the guidance first and standing still if that "
               "finds no verified answer");
    b.bind("verify_candidates", &S::verify_candidates, 8,
           "Besides Ipopt's final point, the best evaluated points that met every constraint are kept; the "
           "first (final point, then by cost) that passes the independent tube check is the answer (0 = the "
           "final point only, when it converged or stopped at a limit meeting every constraint)")
        .range(0, 1000);
    add_forward_reach_parameters(s);  // as mp_sves: here a constraint on the last state
    add_field_smoothing_parameter(s);
    add_tube_parameters(s);
    return b;
  }();
  return bound;
}

SafetyNlpSettings safety_nlp_settings(const Parameters& p, const RobotDescription& robot) {
  SafetyNlpSettings s = ipopt_parameters().read(p);
  s.tube = tube_spec(p, robot);
  s.v_min = robot.min_linear_velocity;
  s.v_max = robot.max_linear_velocity;
  s.w_max = robot.max_angular_velocity;
  return s;
}

SafetyNlpSettings ipopt_defaults(const RobotDescription& robot) {
  return safety_nlp_settings(default_parameters(ipopt_parameters().schema()), robot);
}

}  // namespace saferpath::refiner
