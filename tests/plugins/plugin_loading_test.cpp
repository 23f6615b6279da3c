#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "saferpath/config_validation.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/refiner.h"
#include "saferpath/score_field.h"

namespace saferpath {
namespace {

std::string fixture(const std::string& dir, const std::string& file) {
  return std::string(SAFERPATH_FIXTURE_DIR) + "/" + dir + "/" + file;
}

PluginLoadError load_error(PluginRegistry& registry, const std::string& path) {
  try {
    registry.load_library(path);
  } catch (const PluginLoadError& e) {
    return e;
  }
  ADD_FAILURE() << "loading " << path << " did not fail";
  return PluginLoadError(PluginLoadError::Reason::kBadManifest, "", "");
}

void expect_contains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

TEST(PluginLoading, GoodLibraryLoadsAndCreates) {
  PluginRegistry registry(Logger(LogLevel::kOff));
  registry.load_library(fixture("good", "fixture_good.so"));
  const PluginInfo* info = registry.find(InterfaceKind::kRefiner, "fixture_echo");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->description, "Fixture: echoes the guidance");
  ASSERT_EQ(registry.libraries().size(), 1u);
  EXPECT_EQ(registry.libraries()[0].abi_major, static_cast<std::uint32_t>(SAFERPATH_ABI_MAJOR));
  EXPECT_EQ(registry.libraries()[0].framework_version, SAFERPATH_VERSION_STRING);

  const ConfigNode node = ConfigLoader().load_string("{plugin: fixture_echo, tag: 11}", "t.yaml");
  DiagnosticList d;
  const PluginBlock block = ParameterValidator(&registry).validate_plugin(node, InterfaceKind::kRefiner, "refiner", d);
  ASSERT_TRUE(d.empty());
  RobotDescription robot;
  PluginContext ctx;
  ctx.robot = &robot;
  ctx.registry = &registry;
  std::unique_ptr<Stage> stage = registry.create(block, ctx);
  auto* refiner = dynamic_cast<Refiner*>(stage.get());
  ASSERT_NE(refiner, nullptr);  // type information is shared across the library boundary
  const Trajectory t = Trajectory::from_points({{0, 0}, {1, 0}}, 0.5, Frame::kRobot);
  const UniformScoreField field(-1);
  const RobotState state;
  const Refinement r = refiner->refine({t, field, state});
  EXPECT_EQ(r.iterations, 11);
  EXPECT_EQ(r.status, "echo");
  // The same file again is not loaded twice.
  registry.load_library(fixture("good", "fixture_good.so"));
  EXPECT_EQ(registry.libraries().size(), 1u);
}

TEST(PluginLoading, WrongAbiMajorNamesBothVersions) {
  PluginRegistry registry(Logger(LogLevel::kOff));
  const PluginLoadError e = load_error(registry, fixture("wrong_abi", "fixture_wrong_abi.so"));
  EXPECT_EQ(e.reason(), PluginLoadError::Reason::kAbiMismatch);
  const std::string m = e.what();
  expect_contains(m, "fixture_wrong_abi.so");
  expect_contains(m, "built for SaferPath ABI " + std::to_string(SAFERPATH_ABI_MAJOR + 1) + ".0 (framework 9.0.0");
  expect_contains(m, "this host is SaferPath ABI " + std::to_string(SAFERPATH_ABI_MAJOR) + "." +
                         std::to_string(SAFERPATH_ABI_MINOR) + " (framework " SAFERPATH_VERSION_STRING);
  expect_contains(m, "rebuild the plugin");
  EXPECT_TRUE(registry.list().empty());
}

TEST(PluginLoading, MissingManifestSymbol) {
  PluginRegistry registry(Logger(LogLevel::kOff));
  const PluginLoadError e = load_error(registry, fixture("no_manifest", "fixture_no_manifest.so"));
  EXPECT_EQ(e.reason(), PluginLoadError::Reason::kNotAPlugin);
  expect_contains(e.what(), "not a SaferPath plugin");
  expect_contains(e.what(), "fixture_no_manifest.so has no 'saferpath_plugin_manifest_v1' symbol");
}

TEST(PluginLoading, DuplicateNameAcrossLibrariesNamesBoth) {
  PluginRegistry registry(Logger(LogLevel::kOff));
  registry.load_directories({std::string(SAFERPATH_FIXTURE_DIR) + "/duplicate"});
  ASSERT_EQ(registry.failures().size(), 1u);
  const PluginLoadError& e = registry.failures()[0];
  EXPECT_EQ(e.reason(), PluginLoadError::Reason::kDuplicate);
  expect_contains(e.what(), "duplicate plugin refiner 'fixture_twin'");
  expect_contains(e.what(), "fixture_duplicate_a.so");
  expect_contains(e.what(), "fixture_duplicate_b.so");
  // Using the ambiguous name is an error too, naming both libraries — never a silent pick.
  try {
    registry.get(InterfaceKind::kRefiner, "fixture_twin");
    FAIL();
  } catch (const PluginError& err) {
    expect_contains(err.what(), "more than one library");
    expect_contains(err.what(), "fixture_duplicate_a.so");
    expect_contains(err.what(), "fixture_duplicate_b.so");
  }
}

TEST(PluginLoading, FactoryThatThrowsNamesPluginAndMessage) {
  PluginRegistry registry(Logger(LogLevel::kOff));
  registry.load_library(fixture("throwing", "fixture_throwing_factory.so"));
  DiagnosticList d;
  const PluginBlock block = ParameterValidator(&registry).validate_plugin(
      ConfigLoader().load_string("fixture_throws", "t.yaml"), InterfaceKind::kRefiner, "pipeline.refiner", d);
  ASSERT_TRUE(d.empty());
  RobotDescription robot;
  PluginContext ctx;
  ctx.robot = &robot;
  ctx.registry = &registry;
  ctx.instance = "pipeline.refiner";
  try {
    registry.create(block, ctx);
    FAIL();
  } catch (const PluginError& e) {
    expect_contains(e.what(), "plugin refiner 'fixture_throws'");
    expect_contains(e.what(), "failed to construct for 'pipeline.refiner'");
    expect_contains(e.what(), "intentional construction failure 42");
  }
}

TEST(PluginLoading, UnresolvableSymbolQuotesDlerror) {
  PluginRegistry registry(Logger(LogLevel::kOff));
  const PluginLoadError e = load_error(registry, fixture("unresolved", "fixture_unresolved_symbol.so"));
  EXPECT_EQ(e.reason(), PluginLoadError::Reason::kOpenFailed);
  expect_contains(e.what(), "dlopen failed");
  expect_contains(e.what(), "undefined symbol: saferpath_fixture_symbol_that_does_not_exist");
}

TEST(PluginLoading, NotAnElfFileIsRefusedBeforeDlopen) {
  PluginRegistry registry(Logger(LogLevel::kOff));
  const PluginLoadError e = load_error(registry, fixture("garbage", "not_a_library.so"));
  EXPECT_EQ(e.reason(), PluginLoadError::Reason::kBroken);
  expect_contains(e.what(), "broken plugin library");
  expect_contains(e.what(), "not_a_library.so");
  expect_contains(e.what(), "not an ELF shared library");
}

TEST(PluginLoading, DirectoryScanKeepsGoingAfterFailures) {
  PluginRegistry registry(Logger(LogLevel::kOff));
  registry.load_directories({std::string(SAFERPATH_FIXTURE_DIR) + "/no_manifest", "/nonexistent/folder",
                             std::string(SAFERPATH_FIXTURE_DIR) + "/good"});
  EXPECT_EQ(registry.failures().size(), 1u);
  EXPECT_NE(registry.find(InterfaceKind::kRefiner, "fixture_echo"), nullptr);
}

TEST(PluginLoading, UnknownNameListsAvailableAndSuggestsNearest) {
  PluginRegistry registry(Logger(LogLevel::kOff));
  registry.load_directories({SAFERPATH_BUILD_PLUGIN_DIR});
  try {
    registry.get(InterfaceKind::kRefiner, "passthru");
    FAIL();
  } catch (const PluginError& e) {
    expect_contains(e.what(), "no refiner plugin named 'passthru'");
    expect_contains(e.what(), "available refiner plugins: ");
    expect_contains(e.what(), "passthrough");
    expect_contains(e.what(), "did you mean 'passthrough'?");
  }
}

TEST(PluginLoading, SearchPathOrder) {
  setenv("SAFERPATH_PLUGIN_PATH", "/a:/b", 1);
  const std::vector<std::string> p = PluginRegistry::search_path({"/c"});
  unsetenv("SAFERPATH_PLUGIN_PATH");
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], "/a");
  EXPECT_EQ(p[1], "/b");
  EXPECT_EQ(p[2], "/c");
  EXPECT_EQ(std::filesystem::weakly_canonical(p[3]), std::filesystem::weakly_canonical(SAFERPATH_BUILD_PLUGIN_DIR));
}

// A copy of `source` cut to `size` bytes.
void write_truncated(const std::string& source, const std::filesystem::path& target, std::uintmax_t size) {
  std::ifstream in(source, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), size);
  std::ofstream(target, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(size));
}

TEST(PluginLoading, TruncatedLibrariesAreRefusedAndTheRestOfTheFolderLoads) {
  // Each of these used to kill the process with SIGBUS inside dlopen.
  const std::string good = fixture("good", "fixture_good.so");
  const std::uintmax_t full = std::filesystem::file_size(good);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "saferpath_truncated_plugins";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(good, dir / "b_good.so");
  write_truncated(good, dir / "a_4k.so", 4096);
  write_truncated(good, dir / "c_tenth.so", full / 10);
  write_truncated(good, dir / "d_half.so", full / 2);
  PluginRegistry registry(Logger(LogLevel::kOff));
  registry.load_directories({dir.string()});
  EXPECT_NE(registry.find(InterfaceKind::kRefiner, "fixture_echo"), nullptr);
  ASSERT_EQ(registry.failures().size(), 3u);
  for (const PluginLoadError& e : registry.failures()) {
    EXPECT_EQ(e.reason(), PluginLoadError::Reason::kBroken) << e.what();
    expect_contains(e.what(), "broken plugin library " + e.library());
    expect_contains(e.what(), "truncated: ");
  }
  expect_contains(registry.failures()[0].what(), "a_4k.so: truncated: 4096 bytes");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace saferpath
