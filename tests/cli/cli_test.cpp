// The saferpath command line: exit codes and what it prints.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "../support/cli_run.h"
#include "saferpath/version.h"

namespace {

using Result = saferpath::test::CliResult;

// Runs the command with SAFERPATH_PLUGIN_PATH unset, or set to `plugin_path` when given.
Result run(const std::string& arguments, const std::string& plugin_path = "") {
  return saferpath::test::run_cli(arguments, plugin_path);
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
  const Result workers = run("run " + source("configs/experiments/smoke_corridor.yaml") + " --workers forks");
  EXPECT_EQ(workers.code, 1);
  EXPECT_NE(workers.output.find("--workers must be 'threads' or 'processes', not 'forks'"), std::string::npos)
      << workers.output;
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

TEST(Cli, PluginSearchSaysWhereItLookedAndReadsAConfigsPluginPaths) {
  namespace fs = std::filesystem;
  // Another interface's plugin: named, with the --interface that finds it, and the folders searched.
  const Result other = run("plugins describe mpc --interface refiner");
  EXPECT_EQ(other.code, 3);
  EXPECT_NE(other.output.find("no refiner plugin named 'mpc'; 'mpc' is a tracker plugin (--interface tracker); "
                              "searched: "),
            std::string::npos)
      << other.output;
  // A folder on SAFERPATH_PLUGIN_PATH that does not exist is said, not ignored.
  const Result missing = run("validate " + source("configs/pipelines/minimal.yaml"), "/no/such/plugins");
  EXPECT_EQ(missing.code, 0) << missing.output;
  EXPECT_NE(missing.output.find("plugin folder '/no/such/plugins' does not exist; skipped"), std::string::npos)
      << missing.output;
  // --config: the plugins of a file's plugin_paths (here the fixture plugins' folder).
  const fs::path fixtures = fs::path(SAFERPATH_FIXTURE_DIR) / "good";
  const std::string config = write_temp("with_plugins.yaml", "plugin_paths: [" + fixtures.string() + "]\n");
  const Result with = run("plugins list --config " + config);
  EXPECT_NE(with.output.find("fixture_echo"), std::string::npos) << with.output;
  EXPECT_EQ(run("plugins list").output.find("fixture_echo"), std::string::npos);
  EXPECT_EQ(run("plugins describe fixture_echo --config " + config).code, 0);
}

TEST(Cli, APluginsCrossFieldRuleIsSeenByValidateAndRefusedBeforeTheFirstTrial) {
  namespace fs = std::filesystem;
  const std::string smoke = source("configs/experiments/smoke_corridor.yaml");
  const Result v = run("validate " + smoke + " --set 'methods.saferpath.pipeline.refiner.scale_bounds=[3, 0.2, -3, 3]'");
  EXPECT_EQ(v.code, 2) << v.output;
  EXPECT_NE(v.output.find("methods.saferpath.pipeline.refiner.scale_bounds = '[3.0, 0.2, -3.0, 3.0]': each minimum "
                          "must be below its maximum"),
            std::string::npos)
      << v.output;
  // The same rule for every refiner of the objective (nlopt had no W = I check).
  const Result n = run("validate " + smoke + " --set 'methods.saferpath.pipeline.refiner={plugin: nlopt, scale_bounds: "
                       "[1.5, 3, -3, 3]}'");
  EXPECT_EQ(n.code, 2) << n.output;
  EXPECT_NE(n.output.find("must contain W = I"), std::string::npos) << n.output;
  const fs::path out = fs::temp_directory_path() / "saferpath_cli_cross_field";
  fs::remove_all(out);
  const Result r = run("run " + smoke + " --out " + out.string() +
                       " --set methods.saferpath.pipeline.refiner.min_variance=10");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("min_variance = '10.0': must be below max_variance"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));  // nothing half-written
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

// A plugin folder holding a real plugin library cut to 4 KB (it used to kill every command with
// SIGBUS inside dlopen).
std::string folder_with_a_truncated_plugin() {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "saferpath_cli_truncated_plugin";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string real;
  for (const auto& e : fs::recursive_directory_iterator(SAFERPATH_BUILD_PLUGIN_DIR))
    if (e.path().extension() == ".so") {
      real = e.path().string();
      break;
    }
  std::ifstream in(real, std::ios::binary);
  std::string bytes(4096, '\0');
  in.read(bytes.data(), 4096);
  std::ofstream(dir / "libbroken_copy.so", std::ios::binary) << bytes;
  return dir.string();
}

TEST(Cli, ABrokenLibraryOnThePluginPathIsNamedAndEveryCommandExitsThreeAfterDoingItsWork) {
  const std::string dir = folder_with_a_truncated_plugin();
  const auto with_broken = [&](const std::string& arguments) { return run(arguments, dir); };
  const std::string minimal = source("configs/pipelines/minimal.yaml");
  const std::string named = "broken plugin library " + dir + "/libbroken_copy.so: truncated: 4096 bytes";
  const Result list = with_broken("plugins list");
  EXPECT_EQ(list.code, 3) << list.output;
  EXPECT_NE(list.output.find("passthrough"), std::string::npos) << list.output;  // the rest loaded
  EXPECT_NE(list.output.find(named), std::string::npos) << list.output;
  const Result validate = with_broken("validate " + minimal);
  EXPECT_EQ(validate.code, 3) << validate.output;
  EXPECT_NE(validate.output.find(": valid; robot"), std::string::npos) << validate.output;
  EXPECT_NE(validate.output.find("1 plugin library on the plugin path failed to load"), std::string::npos)
      << validate.output;
  const Result dry = with_broken("dry-run " + minimal + " --frames 2");
  EXPECT_EQ(dry.code, 3) << dry.output;
  EXPECT_NE(dry.output.find("frame 1 "), std::string::npos) << dry.output;
  EXPECT_NE(dry.output.find(named), std::string::npos) << dry.output;
  const Result dump = with_broken("config dump " + minimal);
  EXPECT_EQ(dump.code, 3) << dump.output;
  std::filesystem::remove_all(dir);
}

TEST(Cli, AnOversizedConfigFileIsRefusedBeforeParsing) {
  std::string big = "# padding\n";
  while (big.size() <= (1u << 20)) big += "# " + std::string(1000, 'x') + "\n";
  const std::string file = write_temp("oversized.yaml", big + "pipeline: {}\n");
  const Result r = run("validate " + file);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("oversized.yaml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("more than the 1048576 a configuration file may have"), std::string::npos) << r.output;
}

TEST(Cli, ASignalEndsARunWithItsFinishedTrialsSavedAndTheResumeCommand) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / "saferpath_cli_interrupted";
  fs::remove_all(out);
  const std::string experiment = source("configs/experiments/smoke_corridor.yaml");
  // SIGTERM 2 s after the run has created its results folder (its handlers are installed by then,
  // however slowly a loaded machine loads the plugins), in a run that takes far longer.
  const Result r = run("run " + experiment + " --trials 40 --jobs 2 --quiet --out " + out.string() +
                       " --set seed=21 2>&1 & pid=$!; for i in $(seq 600); do [ -d " + out.string() +
                       " ] && break; sleep 0.1; done; sleep 2; kill -TERM $pid; wait $pid; echo \"exit=$?\"");
  EXPECT_NE(r.output.find("exit=143"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("interrupted by SIGTERM"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("saferpath run " + experiment + " --trials 40 --set seed=21 --out " + out.string() +
                          " --resume"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out / "summary.md"));
  std::ifstream trials(out / "trials.jsonl");
  std::string line;
  std::size_t lines = 0;
  while (std::getline(trials, line)) lines += line.empty() ? 0 : 1;
  EXPECT_NE(r.output.find(" " + std::to_string(lines) + " of 80 (method, trial) pairs are in"), std::string::npos)
      << r.output;
  fs::remove_all(out);
}

TEST(Cli, MethodsRunsOnlyTheSelectedMethodsAndRefusesAPatternThatMatchesNone) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / "saferpath_cli_methods";
  fs::remove_all(out);
  const std::string smoke = source("configs/experiments/smoke_corridor.yaml");
  Result r = run("run " + smoke + " --trials 1 --methods 'safer*,nothing_*' --out " + out.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("no method matches 'nothing_*'; the experiment's methods: baseline, saferpath"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
  r = run("run " + smoke + " --trials 1 --quiet --methods 'safer*' --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("| SaferPath | 1 |"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Baseline"), std::string::npos) << r.output;
  std::ifstream trials(out / "trials.jsonl");
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(trials, line))
    if (!line.empty()) lines.push_back(line);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("\"method\":\"saferpath\""), std::string::npos) << lines[0];
  // The same selection resumes the folder (nothing left to run).
  r = run("run " + smoke + " --trials 1 --quiet --methods 'safer*' --out " + out.string() + " --resume");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("(0 trials run, 1 resumed)"), std::string::npos) << r.output;
  fs::remove_all(out);
}

TEST(Cli, SizesExtentsAndCoefficientsHaveBoundsAndWhatValidatesRunsOrFailsInOurWords) {
  const std::string smoke = source("configs/experiments/smoke_corridor.yaml");
  const auto refused = [&](const std::string& set, const std::string& rule) {
    const Result r = run("validate " + smoke + " --set '" + set + "'");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(rule), std::string::npos) << r.output;
  };
  // Each of these validated before and then ate memory, hung or failed inside OpenCV.
  refused("methods.baseline.pipeline.guidance.waypoints=100000000", "out of range: must be in [1, 1000]");
  refused("robot.camera.image_width=2000000000", "image_width = '2000000000': out of range: must be in [1, 8192]");
  refused("robot.camera.distortion=[2147483647, 0, 0, 0, 0]", "distortion[0] = '2147483647': out of range");
  refused("scene.randomisers=[{kind: box, count: 3, region: [[1.0, 0.4], [1.2e8, 1.15]]}]",
          "out of range: must be in [-1000000, 1000000] (each coordinate)");
  // Within the bounds but too large for the solvability check's grid: our own message, exit 4.
  const Result wide = run("run " + smoke + " --trials 1 --quiet --out " +
                          (std::filesystem::temp_directory_path() / "saferpath_cli_wide").string() +
                          " --set 'scene.randomisers=[{kind: box, count: 3, region: [[1.0, 0.4], [5e5, 1.15]]}]'");
  EXPECT_EQ(wide.code, 4) << wide.output;
  EXPECT_NE(wide.output.find("cells, more than 5e+07: keep the scene's obstacles"), std::string::npos) << wide.output;
  std::filesystem::remove_all(std::filesystem::temp_directory_path() / "saferpath_cli_wide");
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
    // The ONNX graph or its TorchScript twin, whichever the default back end of this build reads.
    const std::string missing = absent + "/" + model + (model == "nomad" ? "/encoder." : "/model.");
    EXPECT_NE(r.output.find("model file not found: " + missing), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(" \u2014 export it with tools/export_onnx.py"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("'pipeline.guidance'"), std::string::npos) << r.output;
  }
  // The shipped paths themselves, unless someone has exported the weights into models/.
  if (!std::filesystem::exists(source("models/gnm/model.onnx"))) {
    const Result r = run("dry-run " + source("configs/pipelines/gnm.yaml") + " --frames 1");
    EXPECT_EQ(r.code, 3);
    EXPECT_NE(r.output.find("model file not found: " + source("models/gnm/model.")), std::string::npos) << r.output;
  }
}

// A folder of `count` uniform 96x96 frames (the turtlebot3 camera's size), img_0.bmp,
// img_5.bmp, img_10.bmp, ... (so that plain string order would be wrong), written by hand as
// 24-bit BMP files (this test does not link OpenCV's image codecs).
std::filesystem::path frames_folder(const std::string& name, int count) {
  const auto dir = std::filesystem::temp_directory_path() / "saferpath_cli_test" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (int i = 0; i < count; ++i) {
    std::ofstream f(dir / ("img_" + std::to_string(i * 5) + ".bmp"), std::ios::binary);
    const int w = 96, h = 96, row = w * 3, size = 54 + row * h;
    const unsigned char header[54] = {'B', 'M', static_cast<unsigned char>(size), static_cast<unsigned char>(size >> 8),
                                      static_cast<unsigned char>(size >> 16), 0, 0, 0, 0, 0, 54, 0, 0, 0, 40, 0, 0, 0,
                                      w, 0, 0, 0, h, 0, 0, 0, 1, 0, 24, 0};
    f.write(reinterpret_cast<const char*>(header), 54);
    for (int k = 0; k < row * h; ++k) f.put(static_cast<char>(100 + (k % 3) * 10 + i));
  }
  return dir;
}

TEST(Cli, ReplayRunsAPipelineOverRecordedFramesWithOdometry) {
  const auto images = frames_folder("replay_odom", 3);
  const std::string odom = write_temp("odom.csv", "time,x,y,yaw\n# recorded at 2 Hz\n10.0,1.0,2.0,0.5\n10.5,1.1,2.05,0.5\n"
                                                  "11.0,1.2,2.1,0.5\n");
  const auto out = std::filesystem::temp_directory_path() / "saferpath_cli_test" / "replay_odom_out";
  std::filesystem::remove_all(out);
  const Result r = run("replay " + source("configs/pipelines/minimal.yaml") + " --images " + images.string() +
                       " --odom " + odom + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("3 frames"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("frame 1 img_5.bmp t=10.50s"), std::string::npos) << r.output;  // natural order
  EXPECT_NE(r.output.find("frame 2 img_10.bmp"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("decision=track"), std::string::npos) << r.output;
  for (const char* f : {"frame_00000.png", "frame_00001.png", "frame_00002.png", "frames.csv"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  EXPECT_FALSE(std::filesystem::exists(out / "replay.avi"));
  std::ifstream csv(out / "frames.csv");
  std::string header, row0, row1;
  std::getline(csv, header);
  std::getline(csv, row0);
  std::getline(csv, row1);
  EXPECT_EQ(header.rfind("frame,image,time,x,y,yaw,guidance", 0), 0u) << header;
  EXPECT_EQ(row1.rfind("1,img_5.bmp,10.5,1.1,2.05,0.5,ok", 0), 0u) << row1;  // the state is the odometry row
}

TEST(Cli, ReplayRunsTheLearnedModelsAndWritesAVideo) {
  const std::string f = source("tests/fixtures/models");
  const auto images = std::filesystem::temp_directory_path() / "saferpath_cli_test" / "replay_models";
  std::filesystem::remove_all(images);
  std::filesystem::create_directories(images);
  for (int i = 0; i < 6; ++i) {
    const std::string name = "frame_" + std::to_string(i) + ".png";
    std::filesystem::copy_file(f + "/images/" + name, images / name);
  }
  const auto out = images.parent_path() / "replay_models_out";
  std::filesystem::remove_all(out);
  // NoMaD exploring, TSM on Depth-Anything-V2, MP-SVES, MPC: the xtiny graphs, a camera of the
  // depth graph's 84x64 frames (the 160x120 recordings are resized to it).
  const Result r = run("replay " + source("configs/pipelines/nomad.yaml") + " --images " + images.string() + " --out " +
                       out.string() + " --video --set pipeline.guidance.model_dir=" + f + "/nomad" +
                       " --set pipeline.guidance.mode=explore --set pipeline.mapper.depth.model=" + f +
                       "/depth_anything_v2/model.onnx --set pipeline.mapper.depth.input_size=56"
                       " --set robot.camera.image_width=84 --set robot.camera.image_height=64");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("context queue filling (3 of 4 frames)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("frame 3 frame_3.png t=1.50s guidance=ok/9 poses"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0 frame(s) with a failed stage"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("resizing every frame to the camera's resolution"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out / "frame_00005.png"));
  EXPECT_GT(std::filesystem::file_size(out / "replay.avi"), 1000u);
}

// A PNG whose header claims `width` x `height` pixels (and holds no image data).
void write_png_header(const std::filesystem::path& file, std::uint32_t width, std::uint32_t height) {
  const auto crc32 = [](const std::string& bytes) {
    std::uint32_t c = 0xffffffffu;
    for (unsigned char b : bytes) {
      c ^= b;
      for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
  };
  const auto be32 = [](std::uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                       static_cast<char>(v)};
  };
  const std::string ihdr = "IHDR" + be32(width) + be32(height) + std::string("\x08\x02\x00\x00\x00", 5);
  const std::string idat = "IDAT" + std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8);  // libpng reads up to here
  const std::string iend = "IEND";
  std::ofstream(file, std::ios::binary) << std::string("\x89PNG\r\n\x1a\n", 8) << be32(13) << ihdr << be32(crc32(ihdr))
                                        << be32(8) << idat << be32(crc32(idat)) << be32(0) << iend << be32(crc32(iend));
}

TEST(Cli, ReplaySkipsUnreadableFramesWithAReasonUnlessStrict) {
  namespace fs = std::filesystem;
  const std::string minimal = source("configs/pipelines/minimal.yaml");
  const auto images = frames_folder("replay_unreadable", 3);  // img_0, img_5, img_10 (.bmp)
  std::ofstream(images / "img_1.png") << "not an image";
  write_png_header(images / "img_2.png", 65535, 65535);  // 4.3 G pixels: OpenCV refuses to decode it
  fs::create_directories(images / "img_3.png");
  fs::create_symlink(images / "gone.png", images / "img_4.png");
  const fs::path out = fs::temp_directory_path() / "saferpath_cli_test" / "replay_unreadable_out";
  fs::remove_all(out);
  const Result r = run("replay " + minimal + " --images " + images.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("skipped " + (images / "img_3.png").string() + ": a folder"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("skipped " + (images / "img_4.png").string() + ": a symbolic link to nothing readable"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("cannot read the image " + (images / "img_1.png").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cannot decode the image " + (images / "img_2.png").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2 unreadable frame(s) (stopped), 2 skipped entries"), std::string::npos) << r.output;
  std::ifstream csv(out / "frames.csv");
  std::string line, all;
  int rows = 0, stops = 0;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    ++rows;
    stops += line.find(",unreadable,0,0,0,-,stop,0,0,") != std::string::npos ? 1 : 0;
  }
  EXPECT_EQ(rows, 5);  // every frame has its row, the unreadable ones a stop
  EXPECT_EQ(stops, 2);
  EXPECT_TRUE(fs::exists(out / "frame_00001.png"));
  const Result strict = run("replay " + minimal + " --images " + images.string() + " --out " + out.string() + " --strict");
  EXPECT_EQ(strict.code, 4) << strict.output;
  EXPECT_NE(strict.output.find("--strict: " + (images / "img_3.png").string()), std::string::npos) << strict.output;
  fs::remove_all(images / "img_3.png");
  fs::remove(images / "img_4.png");
  const Result strict_frame =
      run("replay " + minimal + " --images " + images.string() + " --out " + out.string() + " --strict");
  EXPECT_EQ(strict_frame.code, 4) << strict_frame.output;
  EXPECT_NE(strict_frame.output.find("--strict: cannot read the image " + (images / "img_1.png").string()),
            std::string::npos)
      << strict_frame.output;
  fs::remove_all(out);
}

TEST(Cli, ReplayRefusesMissingOrMismatchedInputs) {
  const std::string minimal = source("configs/pipelines/minimal.yaml");
  EXPECT_EQ(run("replay " + minimal).code, 1);
  const auto empty = frames_folder("replay_empty", 0);
  const Result none = run("replay " + minimal + " --images " + empty.string());
  EXPECT_EQ(none.code, 1);
  EXPECT_NE(none.output.find("no .png, .jpg or .bmp images"), std::string::npos) << none.output;
  const auto images = frames_folder("replay_refuse", 2);
  const std::string short_odom = write_temp("short.csv", "0,0,0,0\n");
  const Result mismatch = run("replay " + minimal + " --images " + images.string() + " --odom " + short_odom);
  EXPECT_EQ(mismatch.code, 1);
  EXPECT_NE(mismatch.output.find("has 1 rows for 2 images"), std::string::npos) << mismatch.output;
  const std::string bad = write_temp("bad.csv", "time,x,y,yaw\n0,0,0,0\n0.5,1,oops,0\n");
  const Result malformed = run("replay " + minimal + " --images " + images.string() + " --odom " + bad);
  EXPECT_EQ(malformed.code, 4);
  EXPECT_NE(malformed.output.find(bad + ":3: expected time,x,y,yaw or time,x,y,yaw,v,omega"), std::string::npos)
      << malformed.output;
}

TEST(Cli, EveryShippedPipelineAndExperimentValidates) {
  int checked = 0;
  for (const char* folder : {"configs/pipelines", "configs/experiments", "configs/experiments/paper", "configs/experiments/paper/learned"}) {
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

TEST(Cli, ShardsRunIntoTheirFoldersAndMergePrintsTheWholeTable) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / "saferpath_cli_shards";
  fs::remove_all(out);
  const std::string smoke = source("configs/experiments/smoke_corridor.yaml");
  for (const char* bad : {"2/2", "1", "x/3"}) {
    const Result r = run("run " + smoke + " --trials 1 --shard " + bad + " --out " + out.string());
    EXPECT_EQ(r.code, 1) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--shard"), std::string::npos) << r.output;
  }
  Result r = run("run " + smoke + " --trials 1 --shard 0/3 --out " + out.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("has 2 (trial, method) units, so at most 2 shards"), std::string::npos) << r.output;

  r = run("run " + smoke + " --trials 1 --quiet --shard 0/2 --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("shard 0/2: 1 (trial, method) units in " + (out / "shards" / "0").string()), std::string::npos)
      << r.output;
  r = run("merge " + out.string());
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("shard 1 of 2 is missing"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("saferpath run " + smoke + " --trials 1 --shard 1/2 --out " + out.string() + " --resume"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(run("run " + smoke + " --trials 1 --quiet --shard 1/2 --out " + out.string()).code, 0);
  r = run("merge " + out.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("| SaferPath | 1 |"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2 (trial, method) units merged from 2 shards"), std::string::npos) << r.output;
  EXPECT_EQ(run("merge").code, 1);
  fs::remove_all(out);
}

TEST(Cli, SlurmWritesAnArrayJobAndADependentMergeWithoutSubmittingOnADryRun) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / "saferpath_cli_slurm";
  fs::remove_all(out);
  const std::string smoke = source("configs/experiments/smoke_corridor.yaml");
  const Result r = run("slurm " + smoke + " --shards 4 --out " + out.string() +
                       " --cpus 2 --partition gpu_small --time 1:30:00 --mem 4G --setup 'module load gcc' "
                       "--sbatch-option=--constraint=avx2 --set seed=9 --dry-run");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("4 shards, 8 units, 2 CPUs each"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sbatch --dependency=afterok:$id " + (out / "slurm" / "merge.sbatch").string()), std::string::npos)
      << r.output;
  std::ifstream in(out / "slurm" / "shards.sbatch");
  const std::string script((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::string& line :
       {std::string("#SBATCH --array=0-3\n"), std::string("#SBATCH --cpus-per-task=2\n"), std::string("#SBATCH --partition=gpu_small\n"),
        std::string("#SBATCH --time=1:30:00\n"), std::string("#SBATCH --mem=4G\n"), std::string("#SBATCH --constraint=avx2\n"),
        "#SBATCH --output=" + out.string() + "/slurm/logs/shard_%a.out\n", std::string("module load gcc\n"),
        " run " + smoke + " --seeds evaluation --set seed=9 --shard \"${SLURM_ARRAY_TASK_ID}/4\" --out " + out.string() +
            " --resume --jobs \"${SLURM_CPUS_PER_TASK:-1}\"\n"})
    EXPECT_NE(script.find(line), std::string::npos) << line << " not in:\n" << script;
  // Every #SBATCH line comes before the first command (sbatch stops reading them there).
  EXPECT_LT(script.rfind("#SBATCH"), script.find("set -euo pipefail"));
  std::ifstream merge_in(out / "slurm" / "merge.sbatch");
  const std::string merge((std::istreambuf_iterator<char>(merge_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(merge.find(" merge " + out.string() + "\n"), std::string::npos) << merge;
  EXPECT_FALSE(fs::exists(out / "shards"));  // nothing ran

  // Refused before anything is written: too many shards, a bad Slurm value, a bad experiment.
  fs::remove_all(out);
  Result bad = run("slurm " + smoke + " --shards 9 --out " + out.string() + " --dry-run");
  EXPECT_EQ(bad.code, 1) << bad.output;
  EXPECT_NE(bad.output.find("at most 8 shards"), std::string::npos) << bad.output;
  bad = run("slurm " + smoke + " --shards 2 --time 'one hour' --out " + out.string() + " --dry-run");
  EXPECT_EQ(bad.code, 1) << bad.output;
  EXPECT_NE(bad.output.find("--time 'one hour'"), std::string::npos) << bad.output;
  bad = run("slurm " + smoke + " --shards 2 --out " + out.string() + " --set trials=0 --dry-run");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("trials"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(out));
}
