// Sharded runs: the partition of units, byte-identical records, and what merge refuses.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "../support/file_text.h"
#include "saferpath/experiment/records.h"
#include "saferpath/experiment/runner.h"
#include "saferpath/experiment/shards.h"

namespace saferpath::experiment {
namespace {

namespace fs = std::filesystem;

TEST(Shards, KOfNIsParsedAndEverythingElseIsRefusedWithTheRule) {
  const Shard s = parse_shard("3/8");
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 8);
  for (const char* bad : {"", "3", "3/", "/8", "a/8", "3/8x", "-1/8", "8/8", "0/0", "1/200000", "3 /8"})
    EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
  try {
    parse_shard("8/8");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("[0, 7]"), std::string::npos) << e.what();
  }
}

TEST(Shards, EveryUnitIsInExactlyOneShardAndSizesDifferByAtMostOne) {
  for (std::size_t units : {1u, 2u, 7u, 8u, 100u, 101u, 2501u})
    for (int count : {1, 2, 3, 4, 7, 8, 64})
      if (static_cast<std::size_t>(count) <= units) {
        std::vector<int> owners(units, 0);
        std::size_t smallest = units, largest = 0, expected_first = 0;
        for (int k = 0; k < count; ++k) {
          const UnitRange r = shard_units(units, {k, count});
          EXPECT_EQ(r.first, expected_first) << units << " units, shard " << k << "/" << count;  // contiguous, in order
          expected_first = r.last;
          for (std::size_t u = r.first; u < r.last; ++u) ++owners[u];
          smallest = std::min(smallest, r.last - r.first);
          largest = std::max(largest, r.last - r.first);
        }
        EXPECT_EQ(expected_first, units);
        for (std::size_t u = 0; u < units; ++u) EXPECT_EQ(owners[u], 1) << "unit " << u << " of " << units << ", N " << count;
        EXPECT_LE(largest - smallest, 1u) << units << " units in " << count << " shards";
      }
}

// The smoke experiment (4 trials x 2 methods = 8 units) run once unsharded and once as 3
// shards; each test works on its own copy of the shards.
class Merge : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("saferpath_shards_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    const ExperimentDocument doc = load();
    run(doc, root_ / "whole", {});
    for (int k = 0; k < 3; ++k) run(doc, root_ / "sharded", Shard{k, 3});
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  static ExperimentDocument load() {
    return load_experiment(std::string(SAFERPATH_SOURCE_DIR) + "/configs/experiments/smoke_corridor.yaml", {}, registry_);
  }
  static RunResult run(const ExperimentDocument& doc, const fs::path& out, std::optional<Shard> shard, bool resume = false) {
    RunOptions o;
    o.out_dir = out.string();
    o.quiet = true;
    o.shard = shard;
    o.resume = resume;
    std::ostringstream ignored;
    return run_experiment(doc, registry_, o, ignored);
  }
  // A fresh copy of the three shards.
  fs::path copy(const std::string& name) {
    const fs::path to = root_ / name;
    fs::remove_all(to);
    fs::copy(root_ / "sharded", to, fs::copy_options::recursive);
    return to;
  }
  static MergeResult merge(const fs::path& dir) {
    std::ostringstream ignored;
    return merge_shards(dir.string(), registry_, false, ignored);
  }
  // What merging `dir` throws ("" if it merges).
  static std::string merge_error(const fs::path& dir) {
    try {
      merge(dir);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }

  static inline PluginRegistry registry_{Logger(LogLevel::kOff)};
  static inline fs::path root_;
};

TEST_F(Merge, ShardsHoldTheirUnitsAndMergeIntoTheRecordsOfOneRunByteForByte) {
  const fs::path dir = copy("ok");
  // 8 units in 3 shards: [0, 2), [2, 5), [5, 8), trial-major.
  EXPECT_EQ(read_trial_records((dir / "shards" / "0" / "trials.jsonl").string()).size(), 2u);
  EXPECT_EQ(read_trial_records((dir / "shards" / "1" / "trials.jsonl").string()).size(), 3u);
  EXPECT_EQ(read_trial_records((dir / "shards" / "2" / "trials.jsonl").string()).size(), 3u);
  EXPECT_FALSE(fs::exists(dir / "shards" / "0" / "summary.md"));  // a part has no summary of its own
  const nlohmann::json shard1 = nlohmann::json::parse(test::file_text(dir / "shards" / "1" / "manifest.json"));
  EXPECT_EQ(shard1["shard"]["first_unit"], 2);
  EXPECT_EQ(shard1["shard"]["last_unit"], 5);

  const MergeResult r = merge(dir);
  EXPECT_EQ(r.shards, 3);
  EXPECT_EQ(r.units, 8u);
  EXPECT_EQ(test::file_text(dir / "trials.jsonl"), test::file_text(root_ / "whole" / "trials.jsonl"));
  EXPECT_EQ(test::file_text(dir / "trials.csv"), test::file_text(root_ / "whole" / "trials.csv"));
  EXPECT_EQ(test::file_text(dir / "config.yaml"), test::file_text(root_ / "whole" / "config.yaml"));
  EXPECT_TRUE(fs::exists(dir / "summary.md"));
  ASSERT_EQ(r.summaries.size(), 2u);
  EXPECT_EQ(r.summaries[1].trials, 4);
  const nlohmann::json manifest = nlohmann::json::parse(test::file_text(dir / "manifest.json"));
  EXPECT_EQ(manifest["merged_shards"].size(), 3u);
  EXPECT_EQ(manifest["trial_seeds"], nlohmann::json::parse(test::file_text(root_ / "whole" / "manifest.json"))["trial_seeds"]);
  // Merging again gives the same files (a merge job that ran twice).
  const std::string first = test::file_text(dir / "trials.jsonl");
  merge(dir);
  EXPECT_EQ(test::file_text(dir / "trials.jsonl"), first);
}

TEST_F(Merge, AMissingOrUnfinishedShardIsNamedWithTheCommandThatRunsIt) {
  fs::path dir = copy("missing");
  fs::remove_all(dir / "shards" / "1");
  std::string e = merge_error(dir);
  EXPECT_NE(e.find("shard 1 of 3 is missing"), std::string::npos) << e;
  EXPECT_NE(e.find("--shard 1/3 --out " + dir.string() + " --resume"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(dir / "trials.jsonl"));  // nothing written

  dir = copy("unfinished");
  fs::remove(dir / "shards" / "2" / "manifest.json");
  e = merge_error(dir);
  EXPECT_NE(e.find("shard 2 of 3 has not finished (3 units recorded"), std::string::npos) << e;

  // A finished shard that lost a record.
  dir = copy("lost");
  const std::string lines = test::file_text(dir / "shards" / "2" / "trials.jsonl");
  std::ofstream(dir / "shards" / "2" / "trials.jsonl") << lines.substr(0, lines.rfind('\n', lines.size() - 2) + 1);
  e = merge_error(dir);
  EXPECT_NE(e.find("trial 3 of method saferpath (shard 2) is missing"), std::string::npos) << e;
}

TEST_F(Merge, AUnitRecordedTwiceOrByTheWrongShardIsRefused) {
  fs::path dir = copy("twice");
  std::string first_line = test::file_text(dir / "shards" / "0" / "trials.jsonl");
  first_line = first_line.substr(0, first_line.find('\n') + 1);
  std::ofstream(dir / "shards" / "1" / "trials.jsonl", std::ios::app) << first_line;
  std::string e = merge_error(dir);
  EXPECT_NE(e.find("trial 0 of method baseline is recorded twice (shard 0 and shard 1, record 4)"), std::string::npos) << e;

  dir = copy("moved");
  std::ofstream(dir / "shards" / "0" / "trials.jsonl") << "";
  std::ofstream(dir / "shards" / "1" / "trials.jsonl", std::ios::app) << first_line;
  e = merge_error(dir);
  EXPECT_NE(e.find("shard 1 holds trial 0 of method baseline, which is not one of its units"), std::string::npos) << e;
}

TEST_F(Merge, ShardsOfAnotherConfigurationCountOrBuildAreRefused) {
  fs::path dir = copy("config");
  const std::string config = test::file_text(dir / "shards" / "2" / "config.yaml");
  std::ofstream(dir / "shards" / "2" / "config.yaml") << std::string(config).replace(config.find("time_limit: 70.0"), 16, "time_limit: 71.0");
  std::string e = merge_error(dir);
  EXPECT_NE(e.find("shard 2 and shard 0 ran different configurations"), std::string::npos) << e;
  EXPECT_NE(e.find("'time_limit: 71.0' vs 'time_limit: 70.0'"), std::string::npos) << e;

  dir = copy("library");
  nlohmann::json manifest = nlohmann::json::parse(test::file_text(dir / "shards" / "1" / "manifest.json"));
  manifest["plugin_libraries"][0]["sha256"] = std::string(64, '0');
  std::ofstream(dir / "shards" / "1" / "manifest.json") << manifest.dump(2);
  e = merge_error(dir);
  EXPECT_NE(e.find("ran different plugin libraries"), std::string::npos) << e;
  EXPECT_NE(e.find(std::string(64, '0')), std::string::npos) << e;

  dir = copy("trials");
  manifest = nlohmann::json::parse(test::file_text(dir / "shards" / "1" / "manifest.json"));
  manifest["trials"] = 5;
  std::ofstream(dir / "shards" / "1" / "manifest.json") << manifest.dump(2);
  e = merge_error(dir);
  EXPECT_NE(e.find("differ in trials (5 vs 4)"), std::string::npos) << e;

  dir = copy("count");
  fs::copy(dir / "shards" / "2", dir / "shards" / "3", fs::copy_options::recursive);
  e = merge_error(dir);
  EXPECT_NE(e.find("shards/3 is beyond the 3 shards"), std::string::npos) << e;
}

TEST_F(Merge, AnUnshardedFolderIsNotMergedIntoAndAShardRefusesAnotherPartitionsRecords) {
  EXPECT_NE(merge_error(root_ / "whole").find("does not exist"), std::string::npos);
  const fs::path dir = copy("unsharded");
  fs::copy_file(root_ / "whole" / "manifest.json", dir / "manifest.json");
  EXPECT_NE(merge_error(dir).find("holds the results of an unsharded run"), std::string::npos);

  // Shard 1 of 3 resumed as shard 1 of 2: its records are not all units of the new partition.
  const fs::path other = copy("repartitioned");
  try {
    run(load(), other, Shard{1, 2}, true);
    ADD_FAILURE() << "a shard folder of another partition was resumed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is not a unit of shard 1/2"), std::string::npos) << e.what();
  }
  // Resuming a finished shard runs nothing and keeps it finished.
  const fs::path again = copy("again");
  const RunResult r = run(load(), again, Shard{1, 3}, true);
  EXPECT_EQ(r.trials_run, 0);
  EXPECT_EQ(r.trials_resumed, 3);
  EXPECT_EQ(test::file_text(again / "shards" / "1" / "trials.jsonl"), test::file_text(root_ / "sharded" / "shards" / "1" / "trials.jsonl"));
  EXPECT_TRUE(fs::exists(again / "shards" / "1" / "manifest.json"));
}

}  // namespace
}  // namespace saferpath::experiment
