#include <gtest/gtest.h>

#include <filesystem>

#include "saferpath/config_node.h"
#include "test_registry.h"

namespace saferpath {
namespace {

using test::TempDir;

const ConfigNode& at(const ConfigNode& n, const std::string& dotted) {
  const ConfigNode* cur = &n;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', start);
    cur = cur->find(dotted.substr(start, dot - start));
    if (cur == nullptr) throw std::runtime_error("no key " + dotted);
    if (dot == std::string::npos) return *cur;
    start = dot + 1;
  }
}

TEST(ConfigLoader, RecordsFileLineAndColumn) {
  TempDir dir;
  const std::string f = dir.write("a.yaml", "top:\n  inner: 5\n  list: [1, 2]\n");
  const ConfigNode n = ConfigLoader().load_file(f);
  const SourceLocation& loc = at(n, "top.inner").location();
  EXPECT_EQ(loc.file, f);
  EXPECT_EQ(loc.line, 2);
  EXPECT_EQ(loc.column, 10);
  EXPECT_EQ(at(n, "top.list").items()[1].location().column, 13);
}

TEST(ConfigLoader, ExtendsDeepMergesLaterWinsListsReplace) {
  TempDir dir;
  dir.write("base.yaml", "a: 1\nmap: {x: 1, y: 2, deep: {k: base}}\nlist: [1, 2, 3]\nkeep: base\n");
  dir.write("mid.yaml", "extends: base.yaml\na: 2\nmap: {y: 20}\n");
  const std::string top = dir.write("top.yaml", "extends: [mid.yaml]\nmap: {deep: {k: top}}\nlist: [9]\n");
  const ConfigNode n = ConfigLoader().load_file(top);
  EXPECT_EQ(at(n, "a").text(), "2");
  EXPECT_EQ(at(n, "map.x").text(), "1");
  EXPECT_EQ(at(n, "map.y").text(), "20");
  EXPECT_EQ(at(n, "map.deep.k").text(), "top");
  ASSERT_EQ(at(n, "list").items().size(), 1u);
  EXPECT_EQ(at(n, "list").items()[0].text(), "9");
  EXPECT_EQ(at(n, "keep").text(), "base");
  EXPECT_EQ(n.find("extends"), nullptr);
  // Locations point at the file that wrote the winning value.
  EXPECT_NE(at(n, "map.y").location().file.find("mid.yaml"), std::string::npos);
  EXPECT_NE(at(n, "keep").location().file.find("base.yaml"), std::string::npos);
}

TEST(ConfigLoader, ANullValueRemovesTheKeyItOverrides) {
  TempDir dir;
  dir.write("base.yaml", "methods: {a: {x: 1}, b: {x: 2}}\nkeep: 1\ndrop: 2\n");
  const std::string top = dir.write("top.yaml", "extends: base.yaml\nmethods: {a: null, c: {x: 3}}\ndrop: ~\nnew: null\n");
  const ConfigNode n = ConfigLoader().load_file(top);
  EXPECT_EQ(n.find("methods")->find("a"), nullptr);
  EXPECT_EQ(at(n, "methods.b.x").text(), "2");
  EXPECT_EQ(at(n, "methods.c.x").text(), "3");
  EXPECT_EQ(n.find("drop"), nullptr);
  EXPECT_EQ(n.find("new"), nullptr);  // nothing to remove: no key either
  EXPECT_EQ(at(n, "keep").text(), "1");
}

TEST(ConfigLoader, APluginSectionNamingAnotherPluginReplacesInsteadOfMerging) {
  TempDir dir;
  dir.write("base.yaml", "refiner: {plugin: mp_sves, particles: 4, threshold: -0.1}\ntracker: {plugin: mpc, horizon: 10}\n");
  const std::string top =
      dir.write("top.yaml", "extends: base.yaml\nrefiner: {plugin: ipopt, threshold: -0.2}\ntracker: {plugin: mpc, dt: 0.2}\n");
  const ConfigNode n = ConfigLoader().load_file(top);
  EXPECT_EQ(at(n, "refiner.plugin").text(), "ipopt");
  EXPECT_EQ(at(n, "refiner.threshold").text(), "-0.2");
  EXPECT_EQ(n.find("refiner")->find("particles"), nullptr);  // an mp_sves parameter: gone
  // The same plugin merges as usual.
  EXPECT_EQ(at(n, "tracker.horizon").text(), "10");
  EXPECT_EQ(at(n, "tracker.dt").text(), "0.2");
}

TEST(ConfigLoader, ExtendsListMergesInOrderAndNestedExtendsIsRelativeToItsFile) {
  TempDir dir;
  dir.write("robots/r.yaml", "name: r\nspeed: 1\n");
  dir.write("parts/one.yaml", "v: one\nrobot: {extends: ../robots/r.yaml, speed: 2}\n");
  dir.write("parts/two.yaml", "v: two\n");
  const std::string top = dir.write("exp/top.yaml", "extends: [../parts/one.yaml, ../parts/two.yaml]\n");
  const ConfigNode n = ConfigLoader().load_file(top);
  EXPECT_EQ(at(n, "v").text(), "two");
  EXPECT_EQ(at(n, "robot.name").text(), "r");
  EXPECT_EQ(at(n, "robot.speed").text(), "2");
}

TEST(ConfigLoader, DetectsExtendsCycles) {
  TempDir dir;
  dir.write("a.yaml", "extends: b.yaml\n");
  dir.write("b.yaml", "x: {extends: c.yaml}\n");
  dir.write("c.yaml", "extends: a.yaml\n");
  try {
    ConfigLoader().load_file((dir.path() / "a.yaml").string());
    FAIL() << "cycle not detected";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("extends cycle"), std::string::npos) << m;
    EXPECT_NE(m.find("c.yaml:1:10"), std::string::npos) << m;
    EXPECT_NE(m.find("a.yaml -> "), std::string::npos) << m;
  }
  dir.write("self.yaml", "extends: self.yaml\n");
  EXPECT_THROW(ConfigLoader().load_file((dir.path() / "self.yaml").string()), ConfigError);
}

TEST(ConfigLoader, MissingExtendedFileNamesTheReferrer) {
  TempDir dir;
  const std::string f = dir.write("a.yaml", "x: 1\nextends: nothere.yaml\n");
  try {
    ConfigLoader().load_file(f);
    FAIL();
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].location.line, 2);
    EXPECT_NE(e.diagnostics()[0].rule.find("file not found"), std::string::npos);
  }
}

TEST(ConfigLoader, SyntaxErrorsAndDuplicateKeysHaveLocations) {
  TempDir dir;
  const std::string bad = dir.write("bad.yaml", "a: 1\nb: [1, 2\n");
  try {
    ConfigLoader().load_file(bad);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos);
  }
  const std::string dup = dir.write("dup.yaml", "a: 1\nb: 2\na: 3\n");
  try {
    ConfigLoader().load_file(dup);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.diagnostics()[0].location.line, 3);
    EXPECT_NE(e.diagnostics()[0].rule.find("duplicate key"), std::string::npos);
  }
}

TEST(ConfigLoader, OverridesSetNestedValuesAsYaml) {
  ConfigNode n = ConfigLoader().load_string("pipeline:\n  refiner: passthrough\n  mapper: {plugin: none}\n", "t.yaml");
  ConfigLoader::apply_overrides(n, {"pipeline.mapper.value=0.5", "pipeline.refiner.threshold=0.1",
                                    "new.section.key=[1, 2]", "seed=7"});
  EXPECT_EQ(at(n, "pipeline.mapper.value").text(), "0.5");
  EXPECT_EQ(at(n, "pipeline.mapper.plugin").text(), "none");
  // A plugin shorthand becomes a block so its parameters can be set.
  EXPECT_EQ(at(n, "pipeline.refiner.plugin").text(), "passthrough");
  EXPECT_EQ(at(n, "pipeline.refiner.threshold").text(), "0.1");
  EXPECT_EQ(at(n, "new.section.key").items().size(), 2u);
  EXPECT_EQ(at(n, "seed").location().file, "--set seed=7");
  EXPECT_THROW(ConfigLoader::apply_overrides(n, {"novalue"}), ConfigError);
  EXPECT_THROW(ConfigLoader::apply_overrides(n, {"new.section.key.x=1"}), ConfigError);  // into a list
  EXPECT_THROW(ConfigLoader::apply_overrides(n, {"a..b=1"}), ConfigError);
}

TEST(ConfigLoader, AnOverrideValueMayExtendFilesRelativeToTheWorkingDirectory) {
  TempDir dir;
  dir.write("tracker.yaml", "plugin: pd\nlookahead: 7\n");
  const std::string top = dir.write("top.yaml", "pipeline: {tracker: {plugin: mpc, horizon: 3}}\n");
  ConfigNode n = ConfigLoader().load_file(top);
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  ConfigLoader::apply_overrides(n, {"pipeline.tracker={extends: tracker.yaml, max_v: 0.3}"});
  std::string missing;
  try {
    ConfigLoader::apply_overrides(n, {"pipeline.mapper={extends: nowhere.yaml}"});
  } catch (const ConfigError& e) {
    missing = e.what();
  }
  std::filesystem::current_path(before);
  EXPECT_EQ(at(n, "pipeline.tracker.plugin").text(), "pd");  // another plugin: replaced, not merged
  EXPECT_EQ(at(n, "pipeline.tracker.lookahead").text(), "7");
  EXPECT_EQ(at(n, "pipeline.tracker.max_v").text(), "0.3");
  EXPECT_EQ(n.find("pipeline")->find("tracker")->find("horizon"), nullptr);
  EXPECT_NE(missing.find("--set pipeline.mapper={extends: nowhere.yaml}"), std::string::npos) << missing;
  EXPECT_NE(missing.find("nowhere.yaml': file not found"), std::string::npos) << missing;
}

TEST(ConfigLoader, AtSaferpathNamesTheShippedConfigsFromAnywhere) {
  TempDir dir;
  const std::string top = dir.write("elsewhere/top.yaml", "robot: {extends: \"@saferpath/robots/go2.yaml\"}\n");
  const ConfigNode n = ConfigLoader().load_file(top);
  EXPECT_EQ(at(n, "robot.name").text(), "go2");
  EXPECT_EQ(at(n, "robot.name").location().file,
            (std::filesystem::path(shipped_configs_dir()) / "robots/go2.yaml").lexically_normal().string());
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(shipped_configs_dir()) / "robots" / "turtlebot3.yaml"));
}

TEST(ConfigLoader, ANullOverrideRemovesTheKey) {
  ConfigNode n = ConfigLoader().load_string("methods:\n  baseline: {label: B}\n  saferpath: {label: S}\nseed: 3\nname: x\n",
                                            "t.yaml");
  ConfigLoader::apply_overrides(n, {"methods.baseline=null", "seed=~", "name=", "missing.key=null"});
  EXPECT_EQ(n.find("methods")->find("baseline"), nullptr);
  EXPECT_NE(n.find("methods")->find("saferpath"), nullptr);
  EXPECT_EQ(n.find("seed"), nullptr);
  EXPECT_EQ(n.find("name"), nullptr);
  EXPECT_EQ(n.find("missing"), nullptr);  // nothing created to remove nothing
  ConfigLoader::apply_overrides(n, {"name=\"\""});  // a quoted empty string is a value, not null
  ASSERT_NE(n.find("name"), nullptr);
  EXPECT_EQ(n.find("name")->text(), "");
}

TEST(ConfigLoader, DumpRoundTrips) {
  const ConfigNode n = ConfigLoader().load_string("a: 1\nb: \"1\"\nc: [x, y]\nd: {e: {f: true}}\n", "t.yaml");
  const ConfigNode again = ConfigLoader().load_string(to_yaml(n), "again.yaml");
  EXPECT_EQ(to_yaml(again), to_yaml(n));
  EXPECT_TRUE(at(again, "b").quoted());
  EXPECT_FALSE(at(again, "a").quoted());
}

}  // namespace
}  // namespace saferpath
