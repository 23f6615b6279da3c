#include "objective_parameters.h"

namespace saferpath::refiner {

void add_tube_parameters(ParameterSchema& s) {
  s.add_double("tube_width", 0.0, "Tube width d across the trajectory; 0 = the robot's width plus 2 tube_margin")
      .unit("m")
      .at_least(0);
  s.add_double("tube_margin", 0.0,
               "With tube_width 0: clearance for tracking error added on each side of the robot's width")
      .unit("m")
      .range(0.0, 2.0);
  s.add_int("tube_lateral_points", 3, "Points across the tube width at each station (1 = centre only)").range(1, 15);
  s.add_int("tube_interpolation", 3, "Extra stations between consecutive waypoints").range(0, 20);
  s.add_int("tube_first_pose", 1, "First waypoint whose tube is checked (0 = the robot itself)").at_least(0);
}

TubeSpec tube_spec(const Parameters& p, const RobotDescription& robot) {
  TubeSpec t;
  t.width = p.get_double("tube_width") > 0 ? p.get_double("tube_width") : robot.width + 2.0 * p.get_double("tube_margin");
  t.lateral_points = static_cast<int>(p.get_int("tube_lateral_points"));
  t.interpolation = static_cast<int>(p.get_int("tube_interpolation"));
  t.first_pose = static_cast<std::size_t>(p.get_int("tube_first_pose"));
  return t;
}

const BoundParameters<ScalingObjectiveSettings>& scaling_objective_parameters() {
  using S = ScalingObjectiveSettings;
  static const BoundParameters<S> bound = [] {
    BoundParameters<S> b;
    bind_safety_terms(b, "search");
    b.bind("regularization_weight", &S::regularization_weight, 0.0, "lambda_r: weight of ||W - I||^2").at_least(0);
    b.bind("smoothness_weight", &S::smoothness_weight, 0.0,
           "Weight of the summed squared segment lengths (official: 5)")
        .at_least(0);
    b.bind("penalty_weight", &S::penalty_weight, 100.0, "Weight of the summed constraint violations max(0, S - delta)")
        .at_least(0);
    ParameterSchema& s = b.schema();
    s.add_doubles("scale_bounds", {0.2, 3.0, -3.0, 3.0},
                  "Box bounds [w_x min, w_x max, w_y min, w_y max]; w_x >= 0.2 keeps a 'feasible' answer from being a "
                  "trajectory shrunk to a standstill, which would never trigger the emergency indicator")
        .length(4, 4);
    s.add_check([](const Parameters& p) {
      const std::vector<double>& v = p.get_doubles("scale_bounds");
      if (!(v[0] < v[1]) || !(v[2] < v[3])) p.fail("scale_bounds", "each minimum must be below its maximum");
      if (!(v[0] <= 1.0 && 1.0 <= v[1] && v[2] <= 1.0 && 1.0 <= v[3]))
        p.fail("scale_bounds", "must contain W = I (the guidance itself)");
    });
    add_forward_reach_parameters(s);
    add_tube_parameters(s);
    return b;
  }();
  return bound;
}

void add_field_smoothing_parameter(ParameterSchema& s) {
  s.add_double("field_smoothing", 0.0,
               "Gaussian smoothing sigma of the score field the solver sees (a gradient across the clipped field's "
               "plateaus, SmoothedScoreField); answers are checked on the unsmoothed field (0 = none)")
      .unit("m")
      .range(0.0, 1.0);
}

void add_forward_reach_parameters(ParameterSchema& s) {
  s.add_double("min_forward_length", 0.0,
               "A feasible refinement reaches at least this far forward (or as far as the guidance, if less); "
               "with min_forward_from: blind_zone, this far beyond the nearest floor the camera sees (0 = no demand)")
      .unit("m")
      .range(0.0, 100.0);
  s.add_enum("min_forward_from", "robot", {"robot", "blind_zone"},
             "robot: min_forward_length from the robot; blind_zone: from the nearest floor the camera sees, so "
             "a refinement never lies only in floor the camera cannot see");
}

double minimum_forward_length(const Parameters& p, const RobotDescription& robot) {
  const double length = p.get_double("min_forward_length");
  if (length <= 0.0) return 0.0;
  return p.get_enum("min_forward_from") == "blind_zone" ? robot.camera.nearest_visible_floor() + length : length;
}

ScalingObjectiveSettings scaling_objective_settings(const Parameters& p, const RobotDescription& robot) {
  ScalingObjectiveSettings s = scaling_objective_parameters().read(p);
  s.min_forward_length = minimum_forward_length(p, robot);
  s.tube = tube_spec(p, robot);
  return s;
}

ScalingObjectiveSettings scaling_objective_defaults(const RobotDescription& robot) {
  return scaling_objective_settings(default_parameters(scaling_objective_parameters().schema()), robot);
}

}  // namespace saferpath::refiner
