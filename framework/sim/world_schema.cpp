#include "saferpath/sim/world_schema.h"

#include <cmath>

namespace saferpath::sim {
namespace {

void add_colour(ParameterSchema& s, const char* name, std::vector<double> value, const char* what) {
  s.add_doubles(name, std::move(value), what).length(3, 3).range(0, 255);
}

void add_layer(ParameterSchema& s, const char* fallback) {
  s.add_enum("layer", fallback, {"prior", "unseen"},
             "`prior`: known when the guidance was made; `unseen`: added at deployment");
}

ParameterSchema floor_schema() {
  ParameterSchema s;
  add_colour(s, "colour", {150, 150, 150}, "Floor colour, RGB 0..255");
  add_colour(s, "checker_colour", {110, 110, 110}, "Colour of every other checker square, RGB 0..255");
  s.add_double("checker_size", 0.5, "Edge of one checker square").unit("m").greater_than(0);
  return s;
}

ParameterSchema box_schema() {
  ParameterSchema s;
  s.add_doubles("centre", {}, "Centre [x, y] of the box outline").unit("m").length(2, 2).required();
  s.add_doubles("size", {}, "Full size [along its x, along its y]").unit("m").length(2, 2).greater_than(0).required();
  s.add_double("yaw", 0.0, "Rotation of the box's x axis from world x (CCW)").unit("rad");
  s.add_double("height", 1.0, "Height above the floor").unit("m").greater_than(0);
  add_colour(s, "colour", {160, 160, 160}, "Colour, RGB 0..255");
  add_layer(s, "prior");
  return s;
}

ParameterSchema cylinder_schema() {
  ParameterSchema s;
  s.add_doubles("centre", {}, "Centre [x, y] of the disc").unit("m").length(2, 2).required();
  s.add_double("radius", 0.0, "Radius").unit("m").greater_than(0).required();
  s.add_double("height", 1.0, "Height above the floor").unit("m").greater_than(0);
  add_colour(s, "colour", {160, 160, 160}, "Colour, RGB 0..255");
  add_layer(s, "prior");
  return s;
}

ParameterSchema wall_schema() {
  ParameterSchema s;
  s.add_points("points", {}, "Polyline vertices [[x, y], ...]; each segment becomes one box")
      .unit("m")
      .length(2, 100000)
      .required();
  s.add_bool("closed", false, "Also join the last vertex to the first");
  s.add_double("thickness", 0.1, "Wall thickness (segments are extended by half of it at both ends)")
      .unit("m")
      .greater_than(0);
  s.add_double("height", 1.0, "Height above the floor").unit("m").greater_than(0);
  add_colour(s, "colour", {200, 200, 190}, "Colour, RGB 0..255");
  add_layer(s, "prior");
  return s;
}

ParameterSchema keep_clear_schema() {
  ParameterSchema s;
  s.add_doubles("centre", {}, "Centre [x, y] of the disc").unit("m").length(2, 2).required();
  s.add_double("radius", 0.0, "Randomised outlines stay at least this far from the centre")
      .unit("m")
      .at_least(0)
      .required();
  return s;
}

ParameterSchema randomiser_schema() {
  ParameterSchema s;
  s.add_enum("kind", "box", {"box", "cylinder"}, "Shape of the drawn obstacles");
  s.add_int("count", 0, "How many obstacles to draw").range(0, 10000).required();
  s.add_points("region", {}, "Axis-aligned region [[x_min, y_min], [x_max, y_max]] holding every outline entirely")
      .unit("m")
      .length(2, 2)
      .required();
  s.add_doubles("size_x", {0.3, 0.3}, "Box size range [lo, hi] along its x").unit("m").length(2, 2).greater_than(0);
  s.add_doubles("size_y", {0.3, 0.3}, "Box size range [lo, hi] along its y").unit("m").length(2, 2).greater_than(0);
  s.add_doubles("yaw", {-M_PI, M_PI}, "Box yaw range [lo, hi]").unit("rad").length(2, 2);
  s.add_doubles("radius", {0.15, 0.15}, "Cylinder radius range [lo, hi]").unit("m").length(2, 2).greater_than(0);
  s.add_doubles("height", {0.5, 0.5}, "Height range [lo, hi]").unit("m").length(2, 2).greater_than(0);
  s.add_double("min_spacing", 0.0, "Smallest outline gap between drawn obstacles (and to fixed ones with avoid_fixed)")
      .unit("m")
      .at_least(0);
  s.add_bool("avoid_fixed", false, "Keep min_spacing to the fixed obstacles (boxes, cylinders, walls) too");
  s.add_section_list("keep_clear", keep_clear_schema(),
                     "Discs the drawn outlines must stay out of (e.g. start and goal)");
  add_colour(s, "colour", {200, 80, 60}, "Colour, RGB 0..255");
  add_layer(s, "unseen");
  s.add_int("max_attempts", 2000, "Draws per obstacle before the world is rejected").at_least(1);
  return s;
}

}  // namespace

ParameterSchema world_schema() {
  ParameterSchema s;
  s.add_string("name", "", "Scene name (for reports)");
  s.add_section("floor", floor_schema(), "The floor plane z = 0: a two-colour checkerboard");
  add_colour(s, "sky_colour", {170, 200, 235}, "Colour of rays that hit nothing, RGB 0..255");
  s.add_section_list("boxes", box_schema(), "Boxes of any yaw");
  s.add_section_list("cylinders", cylinder_schema(), "Upright cylinders");
  s.add_section_list("walls", wall_schema(), "Wall polylines with a thickness");
  s.add_section_list("randomisers", randomiser_schema(), "Obstacles drawn from the trial seed, in order");
  return s;
}

}  // namespace saferpath::sim
