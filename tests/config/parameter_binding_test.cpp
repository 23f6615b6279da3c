// BoundParameters: one declaration per key gives the schema entry and the field it fills.
#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "saferpath/config_error.h"
#include "saferpath/config_node.h"
#include "saferpath/config_validation.h"
#include "saferpath/parameter_binding.h"

namespace saferpath {
namespace {

enum class Mode { kFast, kCareful };

struct Tube {
  double width{};
  int points{};
};

struct Settings {
  double gain{};
  int steps{};
  bool verbose{};
  Mode mode = Mode::kFast;
  std::optional<double> limit;
  std::vector<double> weights;
  double weight_sum{};
  Tube tube;
};

const BoundParameters<Tube>& tube_parameters() {
  static const BoundParameters<Tube> b = [] {
    BoundParameters<Tube> t;
    t.bind("tube_width", &Tube::width, 0.3, "Tube width").unit("m").greater_than(0);
    t.bind("tube_points", &Tube::points, 3, "Points across").range(1, 9);
    return t;
  }();
  return b;
}

const BoundParameters<Settings>& parameters() {
  static const BoundParameters<Settings> b = [] {
    BoundParameters<Settings> s;
    s.bind("gain", &Settings::gain, 1.5, "Gain").at_least(0);
    s.bind("steps", &Settings::steps, 10, "Steps").range(1, 100);
    s.bind("verbose", &Settings::verbose, false, "Talk");
    s.bind_enum("mode", &Settings::mode, "careful", {{"fast", Mode::kFast}, {"careful", Mode::kCareful}}, "Mode");
    s.bind_optional("limit", &Settings::limit, "Limit (none if absent)");
    s.bind("weights", &Settings::weights, {1.0, 2.0}, "Weights").length(2, 2);
    s.derive([](const Parameters& p, Settings& out) { out.weight_sum = p.get_doubles("weights")[0] + p.get_doubles("weights")[1]; });
    s.include(tube_parameters(), &Settings::tube);
    s.schema().add_check([](const Parameters& p) {
      if (p.get_double("gain") > 10.0 * p.get_int("steps")) p.fail("gain", "must not exceed 10 x steps");
    });
    return s;
  }();
  return b;
}

Parameters validate(const std::string& yaml) {
  return ParameterValidator(nullptr).validate_or_throw(ConfigLoader().load_string(yaml, "test.yaml"),
                                                       parameters().schema());
}

TEST(ParameterBinding, DefaultsComeFromTheSchemaAlone) {
  const Settings d = parameters().defaults();
  EXPECT_EQ(d.gain, 1.5);
  EXPECT_EQ(d.steps, 10);
  EXPECT_FALSE(d.verbose);
  EXPECT_EQ(d.mode, Mode::kCareful);
  EXPECT_FALSE(d.limit.has_value());
  EXPECT_EQ(d.weights, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(d.weight_sum, 3.0);
  EXPECT_EQ(d.tube.width, 0.3);
  EXPECT_EQ(d.tube.points, 3);
  // The schema the documentation is generated from says the same.
  EXPECT_EQ(std::get<double>(parameters().schema().find("gain")->default_val()), 1.5);
  EXPECT_FALSE(parameters().schema().find("limit")->has_default());
}

TEST(ParameterBinding, GivenValuesReachTheirFields) {
  const Settings s = parameters().read(
      validate("{gain: 2.5, steps: 3, verbose: true, mode: fast, limit: 0.7, weights: [4, 5], tube_width: 0.5, tube_points: 5}"));
  EXPECT_EQ(s.gain, 2.5);
  EXPECT_EQ(s.steps, 3);
  EXPECT_TRUE(s.verbose);
  EXPECT_EQ(s.mode, Mode::kFast);
  ASSERT_TRUE(s.limit.has_value());
  EXPECT_EQ(*s.limit, 0.7);
  EXPECT_EQ(s.weight_sum, 9.0);
  EXPECT_EQ(s.tube.width, 0.5);
  EXPECT_EQ(s.tube.points, 5);
}

TEST(ParameterBinding, BoundsAndChecksAreTheSchemasErrors) {
  EXPECT_THROW(validate("{steps: 0}"), ConfigError);
  EXPECT_THROW(validate("{tube_points: 10}"), ConfigError);
  try {
    validate("{gain: 50, steps: 2}");
    ADD_FAILURE() << "the cross-field check did not run";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("gain = '50.0': must not exceed 10 x steps"), std::string::npos) << e.what();
  }
}

TEST(ParameterBinding, AppendingAGroupTwiceOrARenamedKeyThatExistsIsAProgrammingError) {
  ParameterSchema schema = tube_parameters().schema();
  EXPECT_THROW(schema.append(tube_parameters().schema()), std::logic_error);
  EXPECT_THROW(schema.add_renamed("tube_width", "tube_points"), std::logic_error);  // old name still declared
  EXPECT_THROW(schema.add_renamed("width", "no_such_key"), std::logic_error);
  schema.add_renamed("width", "tube_width");
  try {
    ParameterValidator(nullptr).validate_or_throw(ConfigLoader().load_string("{width: 0.4}", "t.yaml"), schema);
    ADD_FAILURE() << "a renamed key was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("width: renamed: use 'tube_width'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace saferpath
