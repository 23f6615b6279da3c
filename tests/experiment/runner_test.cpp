// The experiment runner: determinism across job counts, resume, success rules, statistics.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/file_text.h"
#include "saferpath/config_error.h"
#include "saferpath/experiment/paired_statistics.h"
#include "saferpath/experiment/progress_line.h"
#include "saferpath/experiment/records.h"
#include "saferpath/experiment/runner.h"
#include "saferpath/experiment/trial.h"

namespace saferpath::experiment {
namespace {

namespace fs = std::filesystem;

class Runner : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("saferpath_runner_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  ExperimentDocument load(const std::vector<std::string>& overrides = {}) {
    return load_experiment(std::string(SAFERPATH_SOURCE_DIR) + "/configs/experiments/smoke_corridor.yaml", overrides,
                           registry_);
  }
  RunResult run(const ExperimentDocument& doc, const std::string& out, int jobs, std::optional<int> trials = {},
                bool resume = false) {
    RunOptions o;
    o.out_dir = (dir_ / out).string();
    o.jobs = jobs;
    o.trials = trials;
    o.resume = resume;
    o.quiet = true;
    std::ostringstream ignored;
    return run_experiment(doc, registry_, o, ignored);
  }

  PluginRegistry registry_{Logger(LogLevel::kOff)};
  fs::path dir_;
};

TEST_F(Runner, SameSeedGivesIdenticalTrialsWithOneOrTwoJobs) {
  const ExperimentDocument doc = load({"trials=3"});
  run(doc, "one", 1);
  run(doc, "two", 2);
  const std::string a = test::file_text(dir_ / "one" / "trials.jsonl"), b = test::file_text(dir_ / "two" / "trials.jsonl");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  // Paired trials: the baseline and SaferPath records of trial i share the trial seed.
  const std::vector<TrialRecord> records = read_trial_records((dir_ / "one" / "trials.jsonl").string());
  ASSERT_EQ(records.size(), 6u);
  EXPECT_EQ(records[0].seed, records[1].seed);
  EXPECT_NE(records[0].seed, records[2].seed);
  EXPECT_EQ(records[0].trial, 0);
  EXPECT_EQ(records[5].trial, 2);
}

TEST_F(Runner, SolverTimeLimitsDoNotChangeRecordsWithoutMeasuredLatency) {
  // Time limits no solve could meet are ignored: the records are those of the default limits,
  // so they cannot depend on the machine's speed or load either.
  run(load({"trials=1"}), "default", 1);
  run(load({"trials=1", "methods.saferpath.pipeline.tracker.max_solve_time=1e-12",
            "methods.saferpath.pipeline.guidance.planning_time=1e-12"}),
      "tiny", 1);
  EXPECT_EQ(test::file_text(dir_ / "default" / "trials.jsonl"), test::file_text(dir_ / "tiny" / "trials.jsonl"));
}

TEST_F(Runner, AStandAloneTrialGivesTheRecordOfTheRunnersSharedWorld) {
  // The runner builds each trial's world once and shares it (and one route plan) between the
  // methods; a trial run on its own builds everything itself and must give the same record.
  const ExperimentDocument doc = load({"trials=1"});
  run(doc, "run", 1);
  std::istringstream lines(test::file_text(dir_ / "run" / "trials.jsonl"));
  std::string baseline, saferpath;
  std::getline(lines, baseline);
  std::getline(lines, saferpath);
  const TrialResult alone = run_trial(doc.spec, 1, 0, registry_, Logger(LogLevel::kOff));
  EXPECT_EQ(alone.record.method, "saferpath");
  EXPECT_EQ(to_json_line(alone.record), saferpath);
}

TEST_F(Runner, ANullOverrideDropsAMethod) {
  const ExperimentDocument doc = load({"methods.baseline=null"});
  ASSERT_EQ(doc.spec.methods.size(), 1u);
  EXPECT_EQ(doc.spec.methods[0].name, "saferpath");
  EXPECT_THROW(load({"methods.baseline=null", "methods.saferpath=null"}), ConfigError);  // none left
}

TEST_F(Runner, ResumedRunMatchesAnUninterruptedOne) {
  const ExperimentDocument doc = load({"trials=3"});
  run(doc, "full", 2);
  // Interrupted after 2 trials, with a half-written record at the end (a killed run).
  run(doc, "resumed", 1, 2);
  { std::ofstream(dir_ / "resumed" / "trials.jsonl", std::ios::app) << "{\"method\": \"base"; }
  EXPECT_THROW(run(doc, "resumed", 1), std::runtime_error);  // results exist: --resume needed
  const RunResult r = run(doc, "resumed", 2, {}, true);
  EXPECT_EQ(r.trials_resumed, 4);
  EXPECT_EQ(r.trials_run, 2);
  EXPECT_EQ(test::file_text(dir_ / "resumed" / "trials.jsonl"), test::file_text(dir_ / "full" / "trials.jsonl"));
  // The same summary, except wall-time columns (compute time is not deterministic).
  const RunResult again = run(doc, "resumed", 1, {}, true);
  EXPECT_EQ(again.trials_run, 0);
  ASSERT_EQ(again.summaries.size(), r.summaries.size());
  for (std::size_t m = 0; m < r.summaries.size(); ++m) {
    EXPECT_EQ(again.summaries[m].successes, r.summaries[m].successes);
    EXPECT_DOUBLE_EQ(again.summaries[m].path_mean, r.summaries[m].path_mean);
    EXPECT_DOUBLE_EQ(again.summaries[m].collisions_mean, r.summaries[m].collisions_mean);
  }
  // Another configuration must not be resumed into the same folder.
  EXPECT_THROW(run(load({"trials=3", "seed=8"}), "resumed", 1, {}, true), std::runtime_error);
}

// The message of what `f` throws, "" if it does not.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST_F(Runner, TrialsCsvIsTheRecordsAsATableAndTheSummaryNamesTheOverrides) {
  const ExperimentDocument doc = load({"trials=2", "time_limit=65"});
  run(doc, "csv", 1);
  const std::vector<TrialRecord> records = read_trial_records((dir_ / "csv" / "trials.jsonl").string());
  std::istringstream csv(test::file_text(dir_ / "csv" / "trials.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "trial,method,outcome,success,time_s,path_length_m,collisions,min_clearance_m,final_x_m,final_y_m,"
                  "final_yaw_rad,emergency_activations,failed_frames,solvable,seed,closest_to_goal_m");
  for (const TrialRecord& r : records) {
    ASSERT_TRUE(std::getline(csv, line));
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 16u) << line;
    EXPECT_EQ(std::stoi(cells[0]), r.trial);
    EXPECT_EQ(cells[1], r.method);
    EXPECT_EQ(cells[2], r.outcome);
    EXPECT_NEAR(std::stod(cells[5]), r.path_length, 1e-9 * (1 + r.path_length));
    EXPECT_NEAR(std::stod(cells[8]), r.final_pose.x, 1e-8);
    EXPECT_EQ(std::stoull(cells[14]), r.seed);
    // The closest approach can be no farther than the final position, and a success is within the tolerance.
    const double closest = std::stod(cells[15]);
    EXPECT_LE(closest, norm(Point2{r.final_pose.x, r.final_pose.y} - doc.spec.goal) + 1e-9);
    if (r.success) {
      EXPECT_LE(closest, doc.spec.goal_tolerance + 1e-9);
    }
  }
  EXPECT_FALSE(std::getline(csv, line));
  EXPECT_NE(test::file_text(dir_ / "csv" / "summary.md").find("Overrides applied to the experiment file: `--set trials=2` "
                                                   "`--set time_limit=65`"),
            std::string::npos);
}

TEST(ProgressLine, CountsTrialsNotPairsHasNoEtaBeforeAResultAndFitsEightyColumns) {
  const std::vector<MethodProgress> two{{"baseline", 1, 3}, {"saferpath", 3, 3}};
  EXPECT_EQ(progress_line(3, 20, 41.2, 250.0, true, two), "[3/20 trials] 41 s, ETA 4 min; baseline 33% saferpath 100%");
  EXPECT_EQ(progress_line(0, 20, 0.4, 0.0, false, {{"baseline", 0, 0}}), "[0/20 trials] 0 s, ETA -; baseline -");
  EXPECT_EQ(duration_text(7265), "2 h 01 min");
  // Three long method names: short names, and never more than 79 characters.
  const std::vector<MethodProgress> long_names{{"gnm_baseline_with_the_upstream_controller", 0, 2},
                                               {"gnm_tracked_by_the_mpc_control_row", 1, 2},
                                               {"saferpath_on_the_sim_trained_gnm", 2, 2}};
  const std::string line = progress_line(2, 50, 30, 700, true, long_names);
  EXPECT_EQ(line, "[2/50 trials] 30 s, ETA 12 min; m1 0% m2 50% m3 100%");
  std::vector<MethodProgress> many(30, MethodProgress{"m", 1, 1});
  EXPECT_EQ(progress_line(1, 1, 1, 0, true, many).size(), 79u);
}

TEST_F(Runner, AResultsFolderConfigValidatesAndRerunsFromAnywhereAndTheManifestHashesThePlugins) {
  // An experiment naming its plugin folder relative to itself.
  const std::string plugins = fs::relative(SAFERPATH_BUILD_PLUGIN_DIR, dir_).string();
  const fs::path file = dir_ / "relative.yaml";
  std::ofstream(file) << "extends: " << SAFERPATH_SOURCE_DIR << "/configs/experiments/smoke_corridor.yaml\n"
                      << "plugin_paths: [" << plugins << "]\ntrials: 1\n";
  const ExperimentDocument doc = load_experiment(file.string(), {}, registry_);
  RunOptions o;
  o.out_dir = (dir_ / "first").string();
  o.quiet = true;
  o.plugin_libraries = {registry_.libraries().front().path};
  std::ostringstream ignored;
  run_experiment(doc, registry_, o, ignored);
  const std::string config = test::file_text(dir_ / "first" / "config.yaml");
  EXPECT_NE(config.find("plugin_paths: [" + fs::absolute(SAFERPATH_BUILD_PLUGIN_DIR).lexically_normal().string() + "]"),
            std::string::npos)
      << config;
  // Copied elsewhere, the results folder's own config loads and gives the same trials.
  fs::create_directories(dir_ / "elsewhere");
  fs::copy_file(dir_ / "first" / "config.yaml", dir_ / "elsewhere" / "again.yaml");
  PluginRegistry fresh{Logger(LogLevel::kOff)};
  const ExperimentDocument again = load_experiment((dir_ / "elsewhere" / "again.yaml").string(), {}, fresh);
  RunOptions o2 = o;
  o2.out_dir = (dir_ / "second").string();
  run_experiment(again, fresh, o2, ignored);
  EXPECT_EQ(test::file_text(dir_ / "second" / "trials.jsonl"), test::file_text(dir_ / "first" / "trials.jsonl"));
  // manifest.json: each plugin library with the SHA-256 of its bytes (64 hex digits).
  const std::string manifest = test::file_text(dir_ / "first" / "manifest.json");
  EXPECT_NE(manifest.find("\"path\": \"" + o.plugin_libraries[0] + "\""), std::string::npos) << manifest;
  const std::size_t at = manifest.find("\"sha256\": \"");
  ASSERT_NE(at, std::string::npos) << manifest;
  const std::string digest = manifest.substr(at + 11, 64);
  EXPECT_EQ(digest.find_first_not_of("0123456789abcdef"), std::string::npos) << digest;
  EXPECT_EQ(manifest[at + 11 + 64], '"');
  // A folder that does not exist is kept (absolute) and reported by the registry as missing.
  std::ofstream(dir_ / "missing.yaml") << "extends: relative.yaml\nplugin_paths: [no_such_folder]\n";
  PluginRegistry third{Logger(LogLevel::kOff)};
  load_experiment((dir_ / "missing.yaml").string(), {}, third);
  ASSERT_FALSE(third.missing_folders().empty());
  EXPECT_EQ(third.missing_folders().front(), (dir_ / "no_such_folder").string());
}

TEST_F(Runner, AFolderAnotherRunHoldsIsRefused) {
  const ExperimentDocument doc = load({"trials=1"});
  fs::create_directories(dir_ / "busy");
  // What a run in another process holds while it writes: flock on <out>/.lock.
  const int fd = ::open((dir_ / "busy" / ".lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string e = error_of([&] { run(doc, "busy", 1); });
  EXPECT_NE(e.find("another saferpath run is writing to " + (dir_ / "busy").string()), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(dir_ / "busy" / "trials.jsonl"));  // nothing written beside it
  ::close(fd);  // the other run ended: the folder is free
  EXPECT_EQ(run(doc, "busy", 1).trials_run, 2);
}

TEST_F(Runner, AResumeRefusesDuplicateRecordsAndTrialsPastTheOnesAskedFor) {
  const ExperimentDocument doc = load({"trials=2"});
  run(doc, "twice", 1);
  const std::string lines = test::file_text(dir_ / "twice" / "trials.jsonl");
  { std::ofstream(dir_ / "twice" / "trials.jsonl", std::ios::app) << lines.substr(0, lines.find('\n') + 1); }
  std::string e = error_of([&] { run(doc, "twice", 1, {}, true); });
  EXPECT_NE(e.find("holds trial 0 of method baseline twice (records 1 and 5)"), std::string::npos) << e;
  run(doc, "fewer", 1);
  e = error_of([&] { run(doc, "fewer", 1, 1, true); });
  EXPECT_NE(e.find("holds trials up to 1, more than the 1 asked for; resume with --trials 2"), std::string::npos) << e;
  EXPECT_EQ(run(doc, "fewer", 1, 3, true).trials_run, 2);  // more trials than it holds: the rest run
  // A record that cannot be read is named by its line in the file.
  { std::ofstream(dir_ / "fewer" / "trials.jsonl", std::ios::app) << "{\"method\": 3}\n"; }
  e = error_of([&] { run(doc, "fewer", 1, 3, true); });
  EXPECT_NE(e.find((dir_ / "fewer" / "trials.jsonl").string() + ":7: bad trial record"), std::string::npos) << e;
}

TEST_F(Runner, AnInterruptedRunKeepsWhatFinishedAndItsResumeEqualsOneRun) {
  const ExperimentDocument doc = load({"trials=6"});
  run(doc, "full", 1);
  for (const Workers workers : {Workers::kThreads, Workers::kProcesses}) {
    const std::string name = workers == Workers::kThreads ? "threads" : "processes";
    RunOptions o;
    o.out_dir = (dir_ / name).string();
    o.jobs = 2;
    o.workers = workers;
    o.quiet = true;
    o.figures = false;  // trial 0's frame figures would make it the slowest (the file fills in trial order)
    // Stop once the first pair is on disk (threads: checked between pairs; processes: every 100 ms).
    const fs::path trials = dir_ / name / "trials.jsonl";
    o.stop_requested = [&] { return fs::exists(trials) && fs::file_size(trials) > 0; };
    std::ostringstream ignored;
    const RunResult stopped = run_experiment(doc, registry_, o, ignored);
    EXPECT_TRUE(stopped.interrupted) << name;
    EXPECT_EQ(stopped.trials_total, 12);
    EXPECT_GE(stopped.trials_run, 1) << name;
    EXPECT_LT(stopped.trials_run, 12) << name;
    EXPECT_EQ(read_trial_records(trials.string()).size(), static_cast<std::size_t>(stopped.trials_run)) << name;
    EXPECT_FALSE(fs::exists(dir_ / name / "summary.md")) << name;
    const RunResult resumed = run(doc, name, 2, {}, true);
    EXPECT_FALSE(resumed.interrupted);
    EXPECT_EQ(resumed.trials_resumed + resumed.trials_run, 12) << name;
    EXPECT_EQ(test::file_text(trials), test::file_text(dir_ / "full" / "trials.jsonl")) << name;
  }
}

TEST_F(Runner, CameraFrameFiguresAndVideoForTheChosenTrialsOnly) {
  const ExperimentDocument doc =
      load({"trials=2", "time_limit=3", "outputs.frames_first_trial=1", "outputs.frames_every=2",
            "outputs.frames_max=3", "outputs.video=true"});
  const RunResult r = run(doc, "frames", 2);
  EXPECT_EQ(r.trials_run, 4);
  for (const char* method : {"baseline", "saferpath"}) {
    const fs::path folder = dir_ / "frames" / "frames" / method;
    EXPECT_FALSE(fs::exists(folder / "trial_0")) << method;
    ASSERT_TRUE(fs::is_directory(folder / "trial_1")) << method;
    int pngs = 0;
    for (const auto& e : fs::directory_iterator(folder / "trial_1")) pngs += e.path().extension() == ".png";
    // Frames 0 ... 5 in 3 s at 2 Hz: every 2nd, at most 3 (0, 2, 4), and the trial's last ones (5).
    EXPECT_EQ(pngs, 4) << method;
    EXPECT_TRUE(fs::exists(folder / "trial_1" / "frame_00004.png"));
    EXPECT_TRUE(fs::exists(folder / "trial_1" / "frame_00005.png"));  // how the trial ended
    EXPECT_FALSE(fs::exists(folder / "trial_1" / "frame_00003.png"));
    EXPECT_GT(fs::file_size(folder / "trial_1.avi"), 1000u) << method;
  }
  // Figures do not change the results.
  run(load({"trials=2", "time_limit=3"}), "plain", 2);
  EXPECT_EQ(test::file_text(dir_ / "frames" / "trials.jsonl"), test::file_text(dir_ / "plain" / "trials.jsonl"));
  // Every smoke corridor world is solvable, and the records and the table say so.
  for (const TrialRecord& t : read_trial_records((dir_ / "plain" / "trials.jsonl").string())) EXPECT_TRUE(t.solvable);
  EXPECT_NE(test::file_text(dir_ / "plain" / "summary.md").find("Solvable: 2 of 2 trials"), std::string::npos);
}

TEST_F(Runner, SuccessRules) {
  // The baseline follows the centre line to the goal: success, no collision.
  const RunResult goal = run(load({"trials=1"}), "goal", 1);
  EXPECT_EQ(goal.summaries[0].successes, 1);
  EXPECT_EQ(goal.summaries[0].collisions_mean, 0.0);
  // Leave-region success: the region ends 2 m ahead of the start.
  const RunResult leave = run(load({"trials=1", "mission.success=leave_region", "mission.region=[-1, -2, 2, 2]"}), "leave", 1);
  const std::vector<TrialRecord> r = read_trial_records((dir_ / "leave" / "trials.jsonl").string());
  ASSERT_FALSE(r.empty());
  EXPECT_TRUE(r[0].success);
  EXPECT_EQ(r[0].outcome, "success");
  EXPECT_GT(r[0].final_pose.x, 2.0);
  EXPECT_LT(r[0].time, 20.0);
  // A goal out of reach within the time limit: timeout.
  const RunResult late = run(load({"trials=1", "time_limit=5"}), "late", 1);
  EXPECT_EQ(late.summaries[0].successes, 0);
  const TrialRecord late_record = read_trial_records((dir_ / "late" / "trials.jsonl").string())[0];
  EXPECT_EQ(late_record.outcome, "timeout");  // still moving towards the goal at the end
  EXPECT_GT(late_record.last_progress, 4.0);
  EXPECT_EQ(late.summaries[0].outcomes[static_cast<std::size_t>(Outcome::kTimeout)], 1);
  // A goal behind a wall the robot cannot pass: the baseline drives into it and stays there
  // (collision); with a goal tolerance it can never reach and no wall, the robot stops where
  // its guidance ends and makes no more progress (stuck).
  const RunResult blocked = run(load({"trials=1", "time_limit=60", "mission.stuck_time=10",
                                      "scene.boxes=[{centre: [3.0, 0.0], size: [0.2, 3.0], layer: unseen}]",
                                      "methods.saferpath=null"}),
                                "blocked", 1);
  const TrialRecord hit = read_trial_records((dir_ / "blocked" / "trials.jsonl").string())[0];
  EXPECT_FALSE(hit.success);
  EXPECT_GE(hit.collisions, 1);
  EXPECT_EQ(hit.outcome, "collision");
  EXPECT_EQ(blocked.summaries[0].outcomes[static_cast<std::size_t>(Outcome::kCollision)], 1);
}

TEST(TrialOutcome, ClassificationRule) {
  // (success, in contact at end, last contact start, last progress, end time, stuck_time)
  EXPECT_EQ(classify_outcome(true, true, 5.0, 9.0, 9.0, 10.0), Outcome::kSuccess);
  EXPECT_EQ(classify_outcome(false, true, 5.0, 40.0, 60.0, 10.0), Outcome::kCollision);   // never left the contact
  EXPECT_EQ(classify_outcome(false, false, 20.0, 20.0, 60.0, 10.0), Outcome::kCollision); // the contact ended progress
  EXPECT_EQ(classify_outcome(false, false, 5.0, 20.0, 60.0, 10.0), Outcome::kStuck);      // progressed after it
  EXPECT_EQ(classify_outcome(false, false, -1.0, 52.0, 60.0, 10.0), Outcome::kTimeout);   // still progressing
  EXPECT_EQ(classify_outcome(false, false, -1.0, 50.0, 60.0, 10.0), Outcome::kStuck);     // exactly stuck_time
  for (std::size_t i = 0; i < kOutcomeCount; ++i)
    EXPECT_EQ(outcome_from_name(outcome_name(static_cast<Outcome>(i))), static_cast<Outcome>(i));
  EXPECT_THROW(outcome_from_name("goal reached"), std::invalid_argument);
}

TEST(TrialOutcome, DistanceToSuccess) {
  ExperimentSpec goal;
  goal.success = SuccessRule::kReachGoal;
  goal.goal = {3.0, 4.0};
  goal.goal_tolerance = 1.0;
  EXPECT_DOUBLE_EQ(distance_to_success(goal, {0.0, 0.0}), 4.0);
  EXPECT_DOUBLE_EQ(distance_to_success(goal, {3.0, 4.5}), 0.0);
  ExperimentSpec leave;
  leave.success = SuccessRule::kLeaveRegion;
  leave.region = {{-5.0, -2.0}, {5.0, 2.0}};
  EXPECT_DOUBLE_EQ(distance_to_success(leave, {0.0, 0.0}), 2.0);
  EXPECT_DOUBLE_EQ(distance_to_success(leave, {4.5, 0.0}), 0.5);
  EXPECT_DOUBLE_EQ(distance_to_success(leave, {6.0, 0.0}), 0.0);
}

TEST(PairedStatistics, ExactMcNemarKnownValues) {
  // p = min(1, 2 * sum_{i <= min(b, c)} C(b + c, i) / 2^(b + c)), computed by hand.
  EXPECT_DOUBLE_EQ(mcnemar_exact(0, 0).p_value, 1.0);
  EXPECT_NEAR(mcnemar_exact(0, 5).p_value, 2.0 / 32.0, 1e-15);
  EXPECT_NEAR(mcnemar_exact(9, 1).p_value, 22.0 / 1024.0, 1e-15);
  EXPECT_NEAR(mcnemar_exact(3, 12).p_value, 2.0 * (1 + 15 + 105 + 455) / 32768.0, 1e-14);
  EXPECT_DOUBLE_EQ(mcnemar_exact(4, 4).p_value, 1.0);
  EXPECT_EQ(mcnemar_exact(3, 12).only_first, 3);
  EXPECT_EQ(mcnemar_exact(3, 12).only_second, 12);
  // Large counts stay finite and symmetric: 0 of 300 discordant pairs for one side.
  EXPECT_GT(mcnemar_exact(0, 300).p_value, 0.0);
  EXPECT_LT(mcnemar_exact(0, 300).p_value, 1e-80);
  EXPECT_DOUBLE_EQ(mcnemar_exact(7, 20).p_value, mcnemar_exact(20, 7).p_value);
  EXPECT_THROW(mcnemar_exact(-1, 2), std::invalid_argument);
}

TEST(PairedStatistics, BootstrapIntervalOfTheMeanDifference) {
  // Constant differences: every resample has the same mean.
  const PairedDifference constant = bootstrap_mean_difference(std::vector<double>(20, -1.0), 1);
  EXPECT_EQ(constant.pairs, 20);
  EXPECT_DOUBLE_EQ(constant.mean, -1.0);
  EXPECT_DOUBLE_EQ(constant.low, -1.0);
  EXPECT_DOUBLE_EQ(constant.high, -1.0);
  // Half the pairs differ by 1, half by 0: mean 0.5; the resampled mean is Binomial(n, 1/2) / n,
  // so the 95 % interval is close to 0.5 +- 1.96 * sqrt(0.25 / n) = [0.36, 0.64] for n = 50.
  std::vector<double> half(50, 0.0);
  for (std::size_t i = 0; i < 25; ++i) half[i] = 1.0;
  const PairedDifference d = bootstrap_mean_difference(half, 7);
  EXPECT_DOUBLE_EQ(d.mean, 0.5);
  EXPECT_NEAR(d.low, 0.36, 0.03);
  EXPECT_NEAR(d.high, 0.64, 0.03);
  // Seeded: the same interval again, another seed another (close) one.
  const PairedDifference again = bootstrap_mean_difference(half, 7), other = bootstrap_mean_difference(half, 8);
  EXPECT_EQ(again.low, d.low);
  EXPECT_EQ(again.high, d.high);
  EXPECT_NEAR(other.low, d.low, 0.05);
  EXPECT_EQ(bootstrap_mean_difference({}, 1).pairs, 0);
}

TEST_F(Runner, SummaryPairsEveryMethodWithTheFirst) {
  const RunResult r = run(load({"trials=2"}), "paired", 1);
  ASSERT_EQ(r.summaries.size(), 2u);
  EXPECT_FALSE(r.summaries[0].paired);
  ASSERT_TRUE(r.summaries[1].paired);
  EXPECT_EQ(r.summaries[1].collision_difference.pairs, 2);
  const std::vector<TrialRecord> records = read_trial_records((dir_ / "paired" / "trials.jsonl").string());
  int only_first = 0, only_second = 0, difference = 0;
  for (const TrialRecord& a : records)
    for (const TrialRecord& b : records)
      if (a.trial == b.trial && a.method == "baseline" && b.method == "saferpath") {
        only_first += a.success && !b.success;
        only_second += b.success && !a.success;
        difference += b.collisions - a.collisions;
      }
  EXPECT_EQ(r.summaries[1].success_test.only_first, only_first);
  EXPECT_EQ(r.summaries[1].success_test.only_second, only_second);
  EXPECT_DOUBLE_EQ(r.summaries[1].collision_difference.mean, difference / 2.0);
  const std::string md = test::file_text(dir_ / "paired" / "summary.md");
  EXPECT_NE(md.find("McNemar"), std::string::npos);
  EXPECT_NE(md.find("Seeds: evaluation (base 7)"), std::string::npos);
  int outcomes = 0;
  for (int n : r.summaries[1].outcomes) outcomes += n;
  EXPECT_EQ(outcomes, 2);
}

TEST(Summary, CsvColumnsMatchTheirHeaderAndLabelsAreQuoted) {
  MethodSummary a, b;
  a.method = "first";
  a.label = "Baseline (guidance, PD)";  // a comma: quoted
  a.trials = 4;
  a.successes = 3;
  a.outcomes = {3, 1, 0, 0};
  b.method = "second";
  b.label = "say \"hi\"";
  b.trials = 4;
  b.outcomes = {0, 0, 4, 0};
  b.paired = true;
  b.success_test = mcnemar_exact(3, 0);
  b.collision_difference.pairs = 4;
  const std::string csv = summary_csv({a, b});
  // A minimal RFC 4180 reader: fields per line, quotes honoured.
  const auto fields = [](const std::string& line) {
    std::vector<std::string> out(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        out.emplace_back();
      } else {
        out.back() += c;
      }
    }
    return out;
  };
  std::istringstream in(csv);
  std::string header_line, first_line, second_line;
  std::getline(in, header_line);
  std::getline(in, first_line);
  std::getline(in, second_line);
  const std::vector<std::string> header = fields(header_line), first = fields(first_line), second = fields(second_line);
  ASSERT_EQ(first.size(), header.size());
  ASSERT_EQ(second.size(), header.size());
  const auto column = [&](const std::vector<std::string>& row, const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return row[i];
    ADD_FAILURE() << "no column " << name;
    return std::string();
  };
  EXPECT_EQ(column(first, "label"), "Baseline (guidance, PD)");
  EXPECT_EQ(column(second, "label"), "say \"hi\"");
  EXPECT_EQ(column(first, "outcome_success"), "3");
  EXPECT_EQ(column(first, "outcome_collision"), "1");
  EXPECT_EQ(column(second, "outcome_stuck"), "4");
  EXPECT_EQ(column(first, "paired_trials"), "");
  EXPECT_EQ(column(second, "paired_trials"), "4");
  EXPECT_EQ(column(second, "mcnemar_only_reference"), "3");
  EXPECT_EQ(column(second, "mcnemar_p"), "0.25");
}

TEST_F(Runner, TuningSeedsAreAnotherTrialSetAndNeverResumeAsEvaluation) {
  const std::string file = std::string(SAFERPATH_SOURCE_DIR) + "/configs/experiments/smoke_corridor.yaml";
  const ExperimentDocument evaluation = load_experiment(file, {"trials=1"}, registry_);
  const ExperimentDocument tuning = load_experiment(file, {"trials=1"}, registry_, SeedSet::kTuning);
  EXPECT_EQ(evaluation.spec.seed, evaluation.spec.evaluation_seed);
  EXPECT_EQ(tuning.spec.seed, tuning.spec.tuning_seed);
  EXPECT_NE(tuning.spec.seed, evaluation.spec.seed);
  EXPECT_NE(trial_seed(tuning.spec.seed, 0), trial_seed(evaluation.spec.seed, 0));
  run(tuning, "t", 1);
  EXPECT_NE(test::file_text(dir_ / "t" / "summary.md").find("Seeds: tuning"), std::string::npos);
  EXPECT_THROW(run(evaluation, "t", 1, {}, true), std::runtime_error);  // resume into the tuning folder
  // Equal seeds, or tuning without a tuning seed, are refused.
  EXPECT_THROW(load_experiment(file, {"tuning_seed=7", "seed=7"}, registry_), ConfigError);
  EXPECT_THROW(load_experiment(file, {"tuning_seed=null"}, registry_, SeedSet::kTuning), ConfigError);
}

TEST(Summary, WilsonIntervalKnownValues) {
  // Reference values of the Wilson score interval at z = 1.96.
  const Interval a = wilson_interval(8, 10);
  EXPECT_NEAR(a.low, 0.4902, 1e-4);
  EXPECT_NEAR(a.high, 0.9433, 1e-4);
  const Interval all = wilson_interval(50, 50);
  EXPECT_NEAR(all.low, 0.9287, 1e-4);
  EXPECT_DOUBLE_EQ(all.high, 1.0);
  const Interval none = wilson_interval(0, 0);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_EQ(none.high, 1.0);
}

TEST(Records, RoundTripAndPartialLines) {
  TrialRecord r;
  r.method = "m";
  r.trial = 3;
  r.seed = 18446744073709551615ULL;
  r.success = true;
  r.outcome = "success";
  r.last_progress = 11.0;
  r.time = 12.5;
  r.path = {{0, 0}, {1, 0.5}};
  const TrialRecord back = trial_record_from_json(to_json_line(r));
  EXPECT_EQ(back.seed, r.seed);
  EXPECT_EQ(back.outcome, r.outcome);
  EXPECT_EQ(back.last_progress, 11.0);
  ASSERT_EQ(back.path.size(), 2u);
  EXPECT_DOUBLE_EQ(back.path[1].y, 0.5);
  EXPECT_THROW(trial_record_from_json("{\"method\": 3}"), std::runtime_error);
}

}  // namespace
}  // namespace saferpath::experiment
