#include <gtest/gtest.h>

#include "saferpath/config_validation.h"
#include "test_registry.h"

namespace saferpath {
namespace {

using test::TempDir;

ParameterSchema document_schema() {
  ParameterSchema s;
  s.add_plugin("refiner", InterfaceKind::kRefiner, "", "The refiner");
  s.add_int("seed", 0, "Seed").at_least(0);
  return s;
}

// Validates `yaml` written to a file; returns the diagnostics (empty when valid).
std::vector<ConfigDiagnostic> problems(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  static const PluginRegistry registry = test::make_test_registry();
  TempDir dir;
  const std::string f = dir.write("cfg.yaml", yaml);
  ConfigNode root = ConfigLoader().load_file(f);
  ConfigLoader::apply_overrides(root, overrides);
  DiagnosticList d;
  ParameterValidator(&registry).validate(root, document_schema(), "", d);
  return d.items();
}

void expect_one(const std::vector<ConfigDiagnostic>& p, int line, int column, const std::string& key,
                const std::string& value, const std::string& rule_part) {
  ASSERT_EQ(p.size(), 1u) << (p.empty() ? "no problem" : p[0].to_string());
  EXPECT_NE(p[0].location.file.find("cfg.yaml"), std::string::npos);
  EXPECT_EQ(p[0].location.line, line) << p[0].to_string();
  EXPECT_EQ(p[0].location.column, column) << p[0].to_string();
  EXPECT_EQ(p[0].key_path, key);
  EXPECT_EQ(p[0].value, value);
  EXPECT_NE(p[0].rule.find(rule_part), std::string::npos) << p[0].rule;
  const std::string text = p[0].to_string();
  EXPECT_NE(text.find("cfg.yaml:" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + key), std::string::npos)
      << text;
}

TEST(Validation, ValidConfigFillsDefaultsAndTypes) {
  static const PluginRegistry registry = test::make_test_registry();
  TempDir dir;
  const std::string f = dir.write("sub/cfg.yaml",
                                  "refiner:\n  plugin: probe\n  needed: 2\n  model: ../models/m.onnx\n"
                                  "  waypoints: [[0, 0], [0.5, 0.25]]\n  inner: {count: 5}\n");
  const Parameters p = ParameterValidator(&registry).validate_or_throw(ConfigLoader().load_file(f), document_schema());
  const PluginBlock& b = p.get_plugin("refiner");
  EXPECT_EQ(b.plugin, "probe");
  const Parameters& r = b.parameters;
  EXPECT_EQ(r.get_int("iterations"), 10);
  EXPECT_FALSE(r.is_set("iterations"));
  EXPECT_TRUE(r.is_set("needed"));
  EXPECT_DOUBLE_EQ(r.get_double("needed"), 2.0);
  EXPECT_FALSE(r.has("maybe"));
  EXPECT_EQ(r.get_path("model"), (dir.path() / "models/m.onnx").lexically_normal().string());
  EXPECT_DOUBLE_EQ(r.get_points("waypoints")[1].y, 0.25);
  EXPECT_EQ(r.get_section("inner").get_int("count"), 5);
  EXPECT_EQ(r.get_plugin("depth").plugin, "fake_depth");
  EXPECT_EQ(r.get_plugin("depth").parameters.get_double("noise"), 0.0);
  EXPECT_EQ(r.key_path(), "refiner");
  EXPECT_THROW(r.get_double("iterations"), std::logic_error);  // wrong accessor: programming error
  EXPECT_THROW(r.get_double("nope"), std::logic_error);
  EXPECT_THROW(r.get_double("maybe"), std::logic_error);
}

TEST(Validation, UnknownKeySuggestsTheNearest) {
  expect_one(problems("refiner:\n  plugin: probe\n  needed: 1\n  iteratons: 3\n"), 4, 3, "refiner.iteratons", "",
             "did you mean 'iterations'?");
}

TEST(Validation, WrongType) {
  expect_one(problems("refiner: {plugin: probe, needed: 1, iterations: 2.5}\n"), 1, 49, "refiner.iterations", "2.5",
             "expected an integer");
  expect_one(problems("refiner: {plugin: probe, needed: 1, enabled: maybe}\n"), 1, 46, "refiner.enabled", "maybe",
             "expected true or false");
  expect_one(problems("refiner: {plugin: probe, needed: \"1\"}\n"), 1, 34, "refiner.needed", "1", "expected a number");
  expect_one(problems("refiner: {plugin: probe, needed: 1, weights: 3}\n"), 1, 46, "refiner.weights", "3",
             "expected a list of numbers");
}

TEST(Validation, OutOfRange) {
  expect_one(problems("refiner: {plugin: probe, needed: 1, iterations: 0}\n"), 1, 49, "refiner.iterations", "0",
             "must be in [1, 1000]");
  expect_one(problems("refiner: {plugin: probe, needed: 1, gain: 0}\n"), 1, 43, "refiner.gain", "0",
             "must be in (0, 1000000]");  // an open side is held to the default magnitude
  expect_one(problems("refiner: {plugin: probe, needed: 1, weights: [1, -2, 3]}\n"), 1, 50, "refiner.weights[1]", "-2",
             "must be in [0, 1000000]");
  expect_one(problems("refiner: {plugin: probe, needed: 1, weights: [1, 2]}\n"), 1, 46, "refiner.weights", "[1, 2]",
             "must have 3 items");
  expect_one(problems("refiner: {plugin: probe, needed: .nan}\n"), 1, 34, "refiner.needed", ".nan", "finite");
  // The default magnitude holds a side the parameter leaves open, and only that side.
  expect_one(problems("refiner: {plugin: probe, needed: 1, gain: 1000001}\n"), 1, 43, "refiner.gain", "1000001",
             "must be in (0, 1000000]");
  EXPECT_TRUE(problems("refiner: {plugin: probe, needed: 1, gain: 1000000}\n").empty());
  expect_one(problems("refiner: {plugin: probe, needed: -1000001}\n"), 1, 34, "refiner.needed", "-1000001",
             "must be in [-1000000, 1000000]");
}

TEST(Validation, ASchemasCrossFieldChecksRunWithoutConstructingThePlugin) {
  // The probe's factory never runs in validation: the rule is the schema's.
  expect_one(problems("refiner: {plugin: probe, needed: 1, low: 2, high: 1}\n"), 1, 42, "refiner.low", "2.0",
             "must be below high (1.0)");
  EXPECT_TRUE(problems("refiner: {plugin: probe, needed: 1, low: 0.5}\n").empty());
  // A block with other problems is not checked across fields (its values are not all there).
  const auto both = problems("refiner: {plugin: probe, needed: 1, low: 2, high: 1, gain: 0}\n");
  ASSERT_EQ(both.size(), 1u);
  EXPECT_EQ(both[0].key_path, "refiner.gain");
}

TEST(Validation, EnumChoices) {
  expect_one(problems("refiner: {plugin: probe, needed: 1, mode: exakt}\n"), 1, 43, "refiner.mode", "exakt",
             "must be one of: fast, exact (did you mean 'exact'?)");
}

TEST(Validation, MissingRequired) {
  expect_one(problems("refiner:\n  plugin: probe\n"), 2, 3, "refiner.needed", "", "missing required key");
  const auto p = problems("seed: 1\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].key_path, "refiner");
  EXPECT_NE(p[0].rule.find("missing required key"), std::string::npos);
}

TEST(Validation, UnknownPluginListsWhatExistsAndSuggests) {
  expect_one(problems("refiner: {plugin: prob}\n"), 1, 19, "refiner.plugin", "prob",
             "no refiner plugin named 'prob'; available refiner plugins: probe; did you mean 'probe'?");
  // A plugin of another interface is named as such.
  const auto p = problems("refiner: fake_depth\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].rule.find("'fake_depth' is a depth plugin"), std::string::npos) << p[0].rule;
}

TEST(Validation, NestedPluginBlocksAreValidatedToo) {
  expect_one(problems("refiner: {plugin: probe, needed: 1, depth: {plugin: fake_depth, noise: 2}}\n"), 1, 72,
             "refiner.depth.noise", "2", "must be in [0, 1]");
}

TEST(Validation, AllErrorsOfAFileAreReportedTogether) {
  const auto p = problems("seed: -1\nrefiner:\n  plugin: probe\n  iterations: 0\n  mode: x\n  bogus: 1\n");
  ASSERT_EQ(p.size(), 5u);  // seed, iterations, mode, bogus, missing needed
  std::set<std::string> keys;
  for (const auto& d : p) keys.insert(d.key_path);
  EXPECT_EQ(keys, (std::set<std::string>{"seed", "refiner.iterations", "refiner.mode", "refiner.bogus", "refiner.needed"}));
}

TEST(Validation, OverridesAreTypeCheckedAndNameTheCommandLine) {
  const auto p = problems("refiner: {plugin: probe, needed: 1}\n", {"refiner.iterations=many"});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].location.file, "--set refiner.iterations=many");
  EXPECT_EQ(p[0].key_path, "refiner.iterations");
  EXPECT_NE(p[0].rule.find("expected an integer"), std::string::npos);
  EXPECT_TRUE(problems("refiner: {plugin: probe, needed: 1}\n", {"refiner.iterations=20"}).empty());
  const auto unknown = problems("refiner: {plugin: probe, needed: 1}\n", {"refiner.iteration=20"});
  ASSERT_EQ(unknown.size(), 1u);
  EXPECT_NE(unknown[0].rule.find("did you mean 'iterations'"), std::string::npos);
}

TEST(Validation, ResolvedDumpRevalidatesToTheSameValues) {
  static const PluginRegistry registry = test::make_test_registry();
  const ConfigNode root =
      ConfigLoader().load_string("refiner: {plugin: probe, needed: 0.1, label: \"123\", names: [a, 'b c']}\n", "x.yaml");
  const Parameters p = ParameterValidator(&registry).validate_or_throw(root, document_schema());
  const std::string dumped = to_yaml(to_config_node(p));
  const Parameters again =
      ParameterValidator(&registry).validate_or_throw(ConfigLoader().load_string(dumped, "dump.yaml"), document_schema());
  EXPECT_EQ(to_yaml(to_config_node(again)), dumped);
  EXPECT_EQ(again.get_plugin("refiner").parameters.get_string("label"), "123");
  EXPECT_DOUBLE_EQ(again.get_plugin("refiner").parameters.get_double("needed"), 0.1);
}

TEST(Validation, ParametersFailNamesTheValue) {
  static const PluginRegistry registry = test::make_test_registry();
  TempDir dir;
  const std::string f = dir.write("cfg.yaml", "refiner: {plugin: probe, needed: 1, gain: 3}\n");
  const Parameters p = ParameterValidator(&registry).validate_or_throw(ConfigLoader().load_file(f), document_schema());
  try {
    p.get_plugin("refiner").parameters.fail("gain", "must be below needed");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cfg.yaml:1:43: error: refiner.gain = '3.0': must be below needed"),
              std::string::npos)
        << e.what();
  }
}

TEST(NearestName, FindsTyposOnly) {
  EXPECT_EQ(nearest_name("iteratons", {"iterations", "threshold"}), "iterations");
  EXPECT_EQ(nearest_name("zzz", {"iterations", "threshold"}), "");
}

}  // namespace
}  // namespace saferpath

namespace saferpath {
namespace {

ParameterSchema world_like_schema() {
  ParameterSchema box;
  box.add_double("size", 1.0, "Edge").greater_than(0);
  box.add_points("corners", {}, "Corners").optional();
  ParameterSchema method;
  method.add_int("trials", 1, "Trials").at_least(1);
  ParameterSchema s;
  s.add_section_list("boxes", box, "Obstacles");
  s.add_section_map("methods", method, "Methods by name");
  return s;
}

TEST(Validation, SectionListsAndMapsValidateEveryItem) {
  const ConfigNode root = ConfigLoader().load_string(
      "boxes:\n  - {size: 2}\n  - {size: -1}\n  - {sise: 1}\nmethods:\n  a: {trials: 3}\n  b: {trials: 0}\n", "w.yaml");
  DiagnosticList d;
  const Parameters p = ParameterValidator(nullptr).validate(root, world_like_schema(), "", d);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d.items()[0].key_path, "boxes[1].size");
  EXPECT_EQ(d.items()[0].location.line, 3);
  EXPECT_EQ(d.items()[1].key_path, "boxes[2].sise");
  EXPECT_NE(d.items()[1].rule.find("did you mean 'size'"), std::string::npos);
  EXPECT_EQ(d.items()[2].key_path, "methods.b.trials");

  const Parameters ok = ParameterValidator(nullptr).validate_or_throw(
      ConfigLoader().load_string("boxes: [{size: 2}, {}]\nmethods: {x: {}, y: {trials: 4}}\n", "w.yaml"),
      world_like_schema());
  ASSERT_EQ(ok.get_section_list("boxes").size(), 2u);
  EXPECT_DOUBLE_EQ(ok.get_section_list("boxes")[1].get_double("size"), 1.0);
  EXPECT_EQ(ok.get_section_list("boxes")[0].key_path(), "boxes[0]");
  const auto& methods = ok.get_section_map("methods");
  ASSERT_EQ(methods.size(), 2u);
  EXPECT_EQ(methods[0].first, "x");
  EXPECT_EQ(methods[1].second.get_int("trials"), 4);
  // Dumped and re-read, the same values.
  const std::string dumped = to_yaml(to_config_node(ok));
  const Parameters again =
      ParameterValidator(nullptr).validate_or_throw(ConfigLoader().load_string(dumped, "d.yaml"), world_like_schema());
  EXPECT_EQ(to_yaml(to_config_node(again)), dumped);
  // Absent means empty.
  const Parameters empty = ParameterValidator(nullptr).validate_or_throw(ConfigLoader().load_string("{}", "e.yaml"),
                                                                         world_like_schema());
  EXPECT_TRUE(empty.get_section_list("boxes").empty());
  EXPECT_TRUE(empty.get_section_map("methods").empty());
}

}  // namespace
}  // namespace saferpath
