// Seeded random mutations of every shipped pipeline and experiment file: validation either
// accepts a mutated file or refuses it with our own error, never crashes; and what it accepts
// runs (a short trial, or a pipeline built and fed two frames) or fails with our own message,
// never with a raw third-party assertion.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "saferpath/config_error.h"
#include "saferpath/config_node.h"
#include "saferpath/experiment/experiment_spec.h"
#include "saferpath/experiment/trial.h"
#include "saferpath/pipeline.h"
#include "saferpath/pipeline_document.h"
#include "saferpath/plugin_registry.h"

namespace saferpath {
namespace {

namespace fs = std::filesystem;

// The shipped files a mutation starts from: the pipelines without learned models (building those
// loads network files) and every experiment.
std::vector<std::string> shipped_files() {
  std::vector<std::string> files{std::string(SAFERPATH_SOURCE_DIR) + "/configs/pipelines/minimal.yaml"};
  for (const auto& e : fs::recursive_directory_iterator(std::string(SAFERPATH_SOURCE_DIR) + "/configs/experiments"))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// Dotted paths of every map entry of the resolved tree (scalars, lists and maps alike).
void collect_paths(const ConfigNode& node, const std::string& prefix, std::vector<std::string>& out) {
  if (!node.is_map()) return;
  for (const ConfigNode::Entry& e : node.entries()) {
    const std::string path = prefix.empty() ? e.key : prefix + "." + e.key;
    out.push_back(path);
    collect_paths(e.value, path, out);
  }
}

// Values that broke the loader or a later stage before their bounds existed, and plain wrong types.
const std::vector<std::string> kHostileValues{
    "-1", "0", "1", "0.5", "-0.5", "1e308", "-1e308", "2147483647", "-2147483648", "9223372036854775807",
    "100000000", "1.2e8", "nan", "inf", "-inf", "''", "abc", "[]", "[0]", "[1e9, 1e9]", "[-1e9, 1e9, 0, 0, 1e9]",
    "[[1e300, 0]]", "[[0, 0], [0, 0]]", "{a: 1}", "{}", "true", "null", "[[1, 2], [3]]", "{plugin: nowhere}"};

// A raw library failure text: what no error of ours may carry.
bool is_raw_library_failure(const std::string& message) {
  return message.find("OpenCV(") != std::string::npos || message.find("Assertion failed") != std::string::npos ||
         message.find("yaml-cpp") != std::string::npos || message.find("bad_alloc") != std::string::npos ||
         message.find("std::length_error") != std::string::npos;
}

TEST(ConfigMutations, ValidationNeverCrashesAndWhatItAcceptsRunsOrFailsInOurWords) {
  PluginRegistry registry{Logger(LogLevel::kOff)};
  registry.load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
  const std::vector<std::string> files = shipped_files();
  ASSERT_GE(files.size(), 10u);
  std::mt19937_64 random(20261217);
  int refused = 0, accepted = 0, ran = 0;
#if defined(__SANITIZE_ADDRESS__)
  constexpr int kCases = 100;  // a sanitised trial costs several times more
#else
  constexpr int kCases = 400;
#endif
  for (int k = 0; k < kCases; ++k) {
    const std::string& file = files[static_cast<std::size_t>(k) % files.size()];
    const ConfigNode tree = ConfigLoader().load_file(file);
    std::vector<std::string> paths;
    collect_paths(tree, "", paths);
    ASSERT_FALSE(paths.empty()) << file;
    const std::string path = paths[random() % paths.size()];
    // Half the cases a hostile value; the other half a plausible one: a number scaled.
    std::string value = kHostileValues[random() % kHostileValues.size()];
    const ConfigNode* leaf = &tree;
    for (std::size_t from = 0; leaf != nullptr && from <= path.size();) {
      const std::size_t dot = std::min(path.find('.', from), path.size());
      leaf = leaf->find(path.substr(from, dot - from));
      from = dot + 1;
    }
    if (random() % 2 == 0 && leaf != nullptr && leaf->is_scalar()) {
      char* end = nullptr;
      const double v = std::strtod(leaf->text().c_str(), &end);
      if (end != leaf->text().c_str() && *end == '\0') {
        const double factors[] = {0.0, 0.5, 0.9, 1.1, 2.0, 10.0, -1.0};
        value = std::to_string(v * factors[random() % 7]);
      }
    }
    const std::vector<std::string> overrides{path + "=" + value, "trials=1"};
    const bool experiment = tree.find("methods") != nullptr;
    SCOPED_TRACE(file + " --set " + overrides[0]);
    try {
      if (experiment) {
        experiment::ExperimentDocument doc = experiment::load_experiment(file, overrides, registry);
        ++accepted;
        // A short trial of one method: world, solvability, pipeline, a few frames. Experiments that
        // record topomaps (a whole recorder run per trial) and learned models are validated only.
        if (doc.spec.has_topomap) continue;
        doc.spec.time_limit = std::min(doc.spec.time_limit, 1.0);
        experiment::run_trial(doc.spec, static_cast<std::size_t>(k) % doc.spec.methods.size(), 0, registry,
                              Logger(LogLevel::kOff));
        ++ran;
      } else {
        const PipelineDocument doc = load_pipeline_document(file, {overrides[0]}, registry);
        ++accepted;
        Pipeline pipeline(doc.parameters.get_section("pipeline"), doc.robot, registry, Logger(LogLevel::kOff), doc.seed);
        const cv::Mat floor(doc.robot.camera.height(), doc.robot.camera.width(), CV_8UC3, cv::Scalar(128, 118, 105));
        for (std::uint64_t f = 0; f < 2; ++f) {
          Observation o;
          o.sequence = f;
          o.time = 0.5 * static_cast<double>(f);
          o.rgb = floor;
          pipeline.on_frame(o);
          pipeline.on_control(o.state);
        }
        ++ran;
      }
    } catch (const ConfigError& e) {
      ++refused;
      EXPECT_FALSE(is_raw_library_failure(e.what())) << e.what();
    } catch (const std::exception& e) {
      ++refused;
      EXPECT_FALSE(is_raw_library_failure(e.what())) << e.what();
    }
  }
  // Not vacuous: both outcomes occur often.
  EXPECT_GT(refused, kCases / 5);
  EXPECT_GT(accepted, kCases / 5);
  EXPECT_GT(ran, kCases / 10);
}

}  // namespace
}  // namespace saferpath
