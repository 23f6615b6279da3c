// Parameter sweeps: the `sweep:` section's expansion into methods, and its errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "saferpath/config_error.h"
#include "saferpath/experiment/experiment_spec.h"
#include "saferpath/experiment/sweep.h"

namespace saferpath::experiment {
namespace {

ConfigNode expanded(const std::string& yaml) {
  ConfigNode tree = ConfigLoader().load_string(yaml, "sweep.yaml");
  expand_sweep(tree);
  return tree;
}

std::vector<std::string> method_names(const ConfigNode& tree) {
  std::vector<std::string> names;
  for (const ConfigNode::Entry& e : tree.find("methods")->entries()) names.push_back(e.key);
  return names;
}

// The scalar at a dotted path under methods.NAME ("" when absent).
std::string at(const ConfigNode& tree, const std::string& method, const std::vector<std::string>& path) {
  const ConfigNode* node = tree.find("methods")->find(method);
  for (const std::string& key : path) node = node == nullptr ? nullptr : node->find(key);
  return node == nullptr ? "" : node->text();
}

// The diagnostic `expand_sweep` throws for `yaml` (fails the test when it throws none).
ConfigDiagnostic error_of(const std::string& yaml) {
  try {
    expanded(yaml);
  } catch (const ConfigError& e) {
    return e.diagnostics().front();
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return {};
}

constexpr const char* kMethods = R"(
methods:
  baseline: {label: Baseline, pipeline: {refiner: passthrough}}
  saferpath:
    label: SaferPath
    pipeline: {refiner: {plugin: mp_sves, threshold: -0.08}, supervisor: {plugin: emergency_indicator}}
)";

TEST(Sweep, AGridExpandsRowMajorInThePlaceOfItsMethodWithReadableNamesAndLabels) {
  const ConfigNode tree = expanded(std::string(kMethods) + R"(
sweep:
  methods: [saferpath]
  parameters:
    pipeline.refiner.threshold: [0.0, -0.05]
    pipeline.refiner.particles: {from: 16, to: 48, step: 16}
)");
  EXPECT_EQ(tree.find("sweep"), nullptr);
  EXPECT_EQ(method_names(tree),
            (std::vector<std::string>{"baseline", "saferpath__threshold_0p0__particles_16", "saferpath__threshold_0p0__particles_32",
                                      "saferpath__threshold_0p0__particles_48", "saferpath__threshold_-0p05__particles_16",
                                      "saferpath__threshold_-0p05__particles_32", "saferpath__threshold_-0p05__particles_48"}));
  EXPECT_EQ(at(tree, "saferpath__threshold_-0p05__particles_32", {"label"}), "SaferPath (threshold=-0.05, particles=32)");
  EXPECT_EQ(at(tree, "saferpath__threshold_-0p05__particles_32", {"pipeline", "refiner", "threshold"}), "-0.05");
  EXPECT_EQ(at(tree, "saferpath__threshold_-0p05__particles_32", {"pipeline", "refiner", "particles"}), "32");
  // The rest of the method is kept as written.
  EXPECT_EQ(at(tree, "saferpath__threshold_0p0__particles_16", {"pipeline", "refiner", "plugin"}), "mp_sves");
  EXPECT_EQ(at(tree, "saferpath__threshold_0p0__particles_16", {"pipeline", "supervisor", "plugin"}), "emergency_indicator");
  EXPECT_EQ(at(tree, "baseline", {"label"}), "Baseline");
}

TEST(Sweep, RangesGiveEveryStepUpToTheEndAndEvenlySpacedCounts) {
  // 0.1 + 0.1 + 0.1 > 0.3 in floating point: the last value is still in.
  ConfigNode tree = expanded(std::string(kMethods) + R"(
sweep: {methods: [saferpath], parameters: {pipeline.refiner.threshold: {from: 0, to: 0.3, step: 0.1}}}
)");
  EXPECT_EQ(method_names(tree), (std::vector<std::string>{"baseline", "saferpath__threshold_0", "saferpath__threshold_0p1",
                                                          "saferpath__threshold_0p2", "saferpath__threshold_0p3"}));
  tree = expanded(std::string(kMethods) + R"(
sweep: {methods: [saferpath], parameters: {pipeline.refiner.threshold: {from: -0.1, to: 0.1, count: 5}}}
)");
  EXPECT_EQ(method_names(tree), (std::vector<std::string>{"baseline", "saferpath__threshold_-0p1", "saferpath__threshold_-0p05",
                                                          "saferpath__threshold_0", "saferpath__threshold_0p05",
                                                          "saferpath__threshold_0p1"}));
  // Whole numbers stay whole; a step that does not reach `to` stops before it.
  tree = expanded(std::string(kMethods) + R"(
sweep: {methods: [saferpath], parameters: {pipeline.refiner.iterations: {from: 10, to: 35, step: 10}}}
)");
  EXPECT_EQ(method_names(tree), (std::vector<std::string>{"baseline", "saferpath__iterations_10", "saferpath__iterations_20",
                                                          "saferpath__iterations_30"}));
}

TEST(Sweep, EveryMethodByDefaultTheBaseKeptOnRequestAndKeysToldApartBySuffix) {
  const ConfigNode tree = expanded(std::string(kMethods) + R"(
sweep:
  keep_base: true
  parameters:
    pipeline.refiner.threshold: [0.1]
    pipeline.supervisor.threshold: [0.2]
)");
  EXPECT_EQ(method_names(tree),
            (std::vector<std::string>{"baseline", "baseline__refiner_threshold_0p1__supervisor_threshold_0p2", "saferpath",
                                      "saferpath__refiner_threshold_0p1__supervisor_threshold_0p2"}));
  // A plugin switched by the sweep is named by its plugin.
  const ConfigNode plugins = expanded(std::string(kMethods) + R"(
sweep: {methods: [saferpath], parameters: {pipeline.refiner: [{plugin: mp_sves}, {plugin: ipopt, threshold: 0.0}]}}
)");
  EXPECT_EQ(method_names(plugins), (std::vector<std::string>{"baseline", "saferpath__refiner_mp_sves", "saferpath__refiner_ipopt"}));
  EXPECT_EQ(at(plugins, "saferpath__refiner_ipopt", {"label"}), "SaferPath (refiner=ipopt)");
}

TEST(Sweep, MistakesAreNamedWithTheirPlaceKeyValueAndRule) {
  struct Case {
    std::string sweep, key, value, rule;
    int line;
  };
  const std::vector<Case> cases = {
      {"sweep: {method: [saferpath], parameters: {a: [1]}}", "sweep.method", "[saferpath]", "unknown key", 7},
      {"sweep: {methods: [nomad], parameters: {a: [1]}}", "sweep.methods", "nomad", "is not a method", 7},
      {"sweep: {methods: [saferpath]}", "sweep.parameters", "", "is required", 7},
      {"sweep: {parameters: {pipeline.refiner.threshold: []}}", "sweep.parameters.pipeline.refiner.threshold", "[]",
       "at least one value", 7},
      {"sweep: {parameters: {a: {from: 1, to: 2, step: 1, count: 2}}}", "sweep.parameters.a", "{...}", "exactly one of", 7},
      {"sweep: {parameters: {a: {from: 2, to: 1, step: 1}}}", "sweep.parameters.a.to", "1", "must be >= from", 7},
      {"sweep: {parameters: {a: {from: 0, to: 1, step: 0}}}", "sweep.parameters.a.step", "0", "> 0", 7},
      {"sweep: {parameters: {a: {from: 0, to: 1e6, step: 1}}}", "sweep.parameters.a.step", "1", "more than 1000 values", 7},
      {"sweep: {parameters: {a: {from: 0, to: 40, step: 1}, b: {from: 0, to: 40, step: 1}}}", "sweep.parameters", "{...}",
       "more than 1000 combinations", 7},
      {"sweep: {parameters: {a: [0.5, 0p5]}}", "sweep.parameters.a", "0p5", "the same method name", 7},
      {"sweep: {parameters: {a: 3}}", "sweep.parameters.a", "3", "must be a list", 7},
      {"sweep:\n  keep_base: maybe\n  parameters: {a: [1]}", "sweep.keep_base", "maybe", "true or false", 8},
  };
  for (const Case& c : cases) {
    const ConfigDiagnostic d = error_of(std::string(kMethods) + c.sweep + "\n");
    EXPECT_EQ(d.key_path, c.key) << c.sweep;
    EXPECT_EQ(d.value, c.value) << c.sweep;
    EXPECT_NE(d.rule.find(c.rule), std::string::npos) << c.sweep << ": " << d.rule;
    EXPECT_EQ(d.location.file, "sweep.yaml") << c.sweep;
    EXPECT_EQ(d.location.line, c.line) << c.sweep;
  }
}

TEST(Sweep, AnExperimentLoadsItsExpandedMethodsAndAWrongKeyIsReportedThere) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "saferpath_sweep_test";
  fs::create_directories(dir);
  const std::string smoke = std::string(SAFERPATH_SOURCE_DIR) + "/configs/experiments/smoke_corridor.yaml";
  PluginRegistry registry{Logger(LogLevel::kOff)};
  std::ofstream(dir / "grid.yaml") << "extends: " << smoke << "\n"
                                   << "sweep:\n  methods: [saferpath]\n  parameters:\n"
                                   << "    pipeline.refiner.threshold: [-0.1, 0.0]\n";
  const ExperimentDocument doc = load_experiment((dir / "grid.yaml").string(), {}, registry);
  ASSERT_EQ(doc.spec.methods.size(), 3u);
  EXPECT_EQ(doc.spec.methods[1].name, "saferpath__threshold_-0p1");
  EXPECT_EQ(doc.spec.methods[1].label, "SaferPath (threshold=-0.1)");
  EXPECT_DOUBLE_EQ(doc.spec.methods[1].pipeline.get_plugin("refiner").parameters.get_double("threshold"),
                   -0.1);
  EXPECT_DOUBLE_EQ(doc.spec.methods[2].pipeline.get_plugin("refiner").parameters.get_double("threshold"),
                   0.0);
  // --set reaches the sweep before it expands: a nested key replaces the file's dotted one.
  const ExperimentDocument one =
      load_experiment((dir / "grid.yaml").string(), {"sweep.parameters.pipeline.refiner.threshold=[0.05]"}, registry);
  ASSERT_EQ(one.spec.methods.size(), 2u);
  EXPECT_EQ(one.spec.methods[1].name, "saferpath__threshold_0p05");

  std::ofstream(dir / "typo.yaml") << "extends: " << smoke << "\n"
                                   << "sweep:\n  methods: [saferpath]\n  parameters:\n"
                                   << "    pipeline.refiner.treshold: [0.1]\n";
  try {
    load_experiment((dir / "typo.yaml").string(), {}, registry);
    ADD_FAILURE() << "a misspelt swept key was accepted";
  } catch (const ConfigError& e) {
    const ConfigDiagnostic& d = e.diagnostics().front();
    EXPECT_NE(d.key_path.find("treshold"), std::string::npos) << d.to_string();
    EXPECT_EQ(d.location.line, 5) << d.to_string();
    EXPECT_NE(d.location.file.find("typo.yaml"), std::string::npos) << d.to_string();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace saferpath::experiment
