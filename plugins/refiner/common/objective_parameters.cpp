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

void add_scaling_objective_parameters(ParameterSchema& s) {
  s.add_double("threshold", -0.08, "Safety threshold delta: feasible when every tube point scores <= delta").range(-1.0, 1.0);
  s.add_double("search_margin", 0.02,
               "The search demands every tube point <= delta - margin, so that its answers (on the "
               "sparser search tube) survive the dense independent check against delta (official: 0)")
      .range(0.0, 1.0);
  s.add_doubles("tracking_weights", {100.0, 100.0, 50.0}, "Q = diag(q_x, q_y, q_theta) of the tracking term")
      .length(3, 3)
      .at_least(0);
  s.add_double("safety_weight", 50.0, "lambda_s: weight of the summed tube scores").at_least(0);
  s.add_double("regularization_weight", 0.0, "lambda_r: weight of ||W - I||^2").at_least(0);
  s.add_double("smoothness_weight", 0.0, "Weight of the summed squared segment lengths (official: 5)").at_least(0);
  s.add_double("penalty_weight", 100.0, "Weight of the summed constraint violations max(0, S - delta)").at_least(0);
  s.add_doubles("scale_bounds", {0.2, 3.0, -3.0, 3.0},
                "Box bounds [w_x min, w_x max, w_y min, w_y max]; w_x >= 0.2 keeps a 'feasible' answer from being a "
                "trajectory shrunk to a standstill, which would never trigger the emergency indicator")
      .length(4, 4);
  s.add_check([](const Parameters& p) {
    const std::vector<double>& b = p.get_doubles("scale_bounds");
    if (!(b[0] < b[1]) || !(b[2] < b[3])) p.fail("scale_bounds", "each minimum must be below its maximum");
    if (!(b[0] <= 1.0 && 1.0 <= b[1] && b[2] <= 1.0 && 1.0 <= b[3]))
      p.fail("scale_bounds", "must contain W = I (the guidance itself)");
  });
  add_forward_reach_parameters(s);
  add_tube_parameters(s);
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
  ScalingObjectiveSettings s;
  const std::vector<double>& q = p.get_doubles("tracking_weights");
  s.q_x = q[0];
  s.q_y = q[1];
  s.q_theta = q[2];
  s.safety_weight = p.get_double("safety_weight");
  s.regularization_weight = p.get_double("regularization_weight");
  s.smoothness_weight = p.get_double("smoothness_weight");
  s.penalty_weight = p.get_double("penalty_weight");
  s.threshold = p.get_double("threshold");
  s.search_margin = p.get_double("search_margin");
  s.min_forward_length = minimum_forward_length(p, robot);
  s.tube = tube_spec(p, robot);
  return s;
}

}  // namespace saferpath::refiner
