#include "test_registry.h"

#include <atomic>
#include <random>

#include "saferpath/depth_estimator.h"
#include "saferpath/refiner.h"

namespace saferpath::test {
namespace {

struct NullStage : Refiner {
  Refinement refine(const RefinementRequest&) override { return {}; }
};
struct NullDepth : DepthEstimator {
  cv::Mat estimate(const Observation&) override { return {}; }
};

}  // namespace

PluginRegistry make_test_registry() {
  PluginRegistry registry(Logger(LogLevel::kOff));
  ParameterSchema depth;
  depth.add_double("noise", 0.0, "Noise std").range(0, 1);
  registry.add({InterfaceKind::kDepth, "fake_depth", "test depth", "", depth,
                [](const Parameters&, const PluginContext&) { return std::make_unique<NullDepth>(); }});

  ParameterSchema s;
  s.add_bool("enabled", true, "A switch");
  s.add_int("iterations", 10, "Iterations").at_least(1).at_most(1000);
  s.add_double("threshold", -0.08, "Safety threshold").unit("1").range(-1, 1);
  s.add_double("gain", 1.0, "Strictly positive").greater_than(0);
  s.add_string("label", "x", "A label");
  s.add_path("model", "", "A model file");
  s.add_enum("mode", "fast", {"fast", "exact"}, "A choice");
  s.add_doubles("weights", {1, 2, 3}, "Three weights").length(3, 3).at_least(0);
  s.add_strings("names", {}, "Some names");
  s.add_points("waypoints", {{0, 0}, {1, 0}}, "Points").length(1, 50);
  s.add_double("needed", 0, "A required number").required();
  s.add_double("maybe", 0, "An optional number").optional();
  ParameterSchema nested;
  nested.add_int("count", 3, "A count").at_least(0);
  s.add_section("inner", nested, "A nested section");
  s.add_plugin("depth", InterfaceKind::kDepth, "fake_depth", "A depth sub-plugin");
  s.add_double("low", 0.0, "Below high");
  s.add_double("high", 1.0, "Above low");
  s.add_check([](const Parameters& p) {
    if (!(p.get_double("low") < p.get_double("high"))) p.fail("low", "must be below high (" + p.value_text("high") + ")");
  });
  registry.add({InterfaceKind::kRefiner, "probe", "test refiner", "", s,
                [](const Parameters&, const PluginContext&) { return std::make_unique<NullStage>(); }});
  return registry;
}

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  std::random_device rd;
  path_ = std::filesystem::temp_directory_path() /
          ("saferpath_test_" + std::to_string(rd()) + "_" + std::to_string(counter++));
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
  const std::filesystem::path p = path_ / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace saferpath::test
