// The saferpath command line: exit codes and what it prints.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "saferpath/version.h"

namespace {

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr
};

Result run(const std::string& arguments) {
  const std::string command = "env -u SAFERPATH_PLUGIN_PATH '" + std::string(SAFERPATH_CLI) + "' " + arguments + " 2>&1";
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buffer{};
  while (std::size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) r.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string source(const std::string& relative) { return std::string(SAFERPATH_SOURCE_DIR) + "/" + relative; }

std::string write_temp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "saferpath_cli_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(Cli, VersionAndHelp) {
  const Result v = run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.output.find("saferpath " SAFERPATH_VERSION_STRING), std::string::npos) << v.output;
  const Result h = run("--help");
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.output.find("exit codes"), std::string::npos);
  EXPECT_EQ(run("frobnicate").code, 1);
  EXPECT_EQ(run("dry-run " + source("configs/pipelines/minimal.yaml") + " --frames zero").code, 1);
}

TEST(Cli, PluginsListAndDescribe) {
  const Result list = run("plugins list");
  EXPECT_EQ(list.code, 0) << list.output;
  for (const char* name : {"fixed", "none", "passthrough", "pd"}) EXPECT_NE(list.output.find(name), std::string::npos);
  const Result describe = run("plugins describe pd");
  EXPECT_EQ(describe.code, 0);
  EXPECT_NE(describe.output.find("lookahead"), std::string::npos);
  EXPECT_NE(describe.output.find("rad/s"), std::string::npos);
  const Result typo = run("plugins describe pdd");
  EXPECT_EQ(typo.code, 3);
  EXPECT_NE(typo.output.find("did you mean 'pd'?"), std::string::npos) << typo.output;
}

TEST(Cli, ValidateRefusesBadConfigWithFileLineColumn) {
  const std::string bad = write_temp("bad.yaml",
                                     "robot: {extends: " + source("configs/robots/turtlebot3.yaml") +
                                         "}\npipeline:\n  guidance: {plugin: fixed, waypoints: [[1, 0]]}\n"
                                         "  mapper: none\n  refiner: {plugin: passthrough, threshhold: 0}\n"
                                         "  supervisor: passthrough\n  tracker: {plugin: pd, max_v: -1}\n");
  const Result r = run("validate " + bad);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:5:34: error: pipeline.refiner.threshhold: unknown key (did you mean 'threshold'?)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("bad.yaml:7:32: error: pipeline.tracker.max_v = '-1': out of range"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("2 configuration errors"), std::string::npos);

  const Result ok = run("validate " + source("configs/pipelines/minimal.yaml"));
  EXPECT_EQ(ok.code, 0) << ok.output;
  const Result overridden = run("validate " + source("configs/pipelines/minimal.yaml") + " --set seed=-4");
  EXPECT_EQ(overridden.code, 2);
  EXPECT_NE(overridden.output.find("--set seed=-4: error: seed = '-4'"), std::string::npos) << overridden.output;
}

TEST(Cli, ConfigDumpIsResolvedAndRevalidates) {
  const Result dump = run("config dump " + source("configs/pipelines/minimal.yaml") + " --set seed=5");
  ASSERT_EQ(dump.code, 0) << dump.output;
  EXPECT_NE(dump.output.find("seed: 5"), std::string::npos);
  EXPECT_NE(dump.output.find("fx: 51.3"), std::string::npos);     // from the extended robot file
  EXPECT_NE(dump.output.find("lookahead: 3"), std::string::npos);  // a default filled in
  const std::string dumped = write_temp("dumped.yaml", dump.output);
  EXPECT_EQ(run("validate " + dumped).code, 0);
}

TEST(Cli, DryRunRunsThePipeline) {
  const Result r = run("dry-run " + source("configs/pipelines/minimal.yaml") + " --frames 3");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("frame 2 "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("decision=track"), std::string::npos);
  EXPECT_NE(r.output.find("0 frame(s) with a failed stage"), std::string::npos);
}

}  // namespace

namespace {

// The pipelines of the learned models validate without their weights (validation does not
// construct plugins), and running one without its weights fails with the export hint.
TEST(Cli, ModelPipelinesWithoutWeightsSayWhereTheFileIsAndHowToExportIt) {
  const std::string absent = (std::filesystem::temp_directory_path() / "saferpath_cli_no_models").string();
  std::filesystem::remove_all(absent);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"gnm", "pipeline.guidance.model=" + absent + "/gnm/model.onnx"},
      {"vint", "pipeline.guidance.model=" + absent + "/vint/model.onnx"},
      {"nomad", "pipeline.guidance.model_dir=" + absent + "/nomad"}};
  for (const auto& [model, set] : cases) {
    const std::string file = source("configs/pipelines/" + model + ".yaml");
    EXPECT_EQ(run("validate " + file).code, 0) << model;
    const Result r = run("dry-run " + file + " --frames 1 --set " + set);
    EXPECT_EQ(r.code, 3) << r.output;
    const std::string missing = absent + "/" + model + (model == "nomad" ? "/encoder.onnx" : "/model.onnx");
    EXPECT_NE(r.output.find("model file not found: " + missing +
                            " \u2014 export it with tools/export_onnx.py (see docs/models.md)"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("'pipeline.guidance'"), std::string::npos) << r.output;
  }
  // The shipped paths themselves, unless someone has exported the weights into models/.
  if (!std::filesystem::exists(source("models/gnm/model.onnx"))) {
    const Result r = run("dry-run " + source("configs/pipelines/gnm.yaml") + " --frames 1");
    EXPECT_EQ(r.code, 3);
    EXPECT_NE(r.output.find("model file not found: " + source("models/gnm/model.onnx")), std::string::npos) << r.output;
  }
}

TEST(Cli, EveryShippedPipelineAndExperimentValidates) {
  int checked = 0;
  for (const char* folder : {"configs/pipelines", "configs/experiments", "configs/experiments/paper"}) {
    for (const auto& entry : std::filesystem::directory_iterator(source(folder))) {
      if (entry.path().extension() != ".yaml") continue;
      const Result r = run("validate " + entry.path().string());
      EXPECT_EQ(r.code, 0) << entry.path() << "\n" << r.output;
      ++checked;
    }
  }
  EXPECT_GE(checked, 7);
}

}  // namespace
