// Forked worker processes: every reply arrives, the caller's memory is untouched, and errors
// (an exception, a crash) end the run with a message. Also the runner with process workers
// gives the records of the thread workers. A separate test program: fork() copies only the
// calling thread, so these tests run before anything here starts threads (OpenCV's pool).
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include "../support/file_text.h"
#include "saferpath/experiment/runner.h"
#include "worker_processes.h"

namespace saferpath::experiment {
namespace {

namespace fs = std::filesystem;

TEST(WorkerProcesses, EveryTaskIsRunOnceAndItsReplyArrives) {
  int touched = 0;  // changed in the workers' copies only
  std::set<std::size_t> seen;
  std::string joined;
  run_in_worker_processes(
      3, 10,
      [&](std::size_t task) {
        ++touched;
        return "task " + std::to_string(task) + std::string(100000 * (task % 2), 'x');  // larger than a pipe buffer
      },
      [&](std::size_t task, const std::string& reply) {
        EXPECT_TRUE(seen.insert(task).second) << "task " << task << " replied twice";
        EXPECT_EQ(reply.substr(0, reply.find('x')), "task " + std::to_string(task));
        EXPECT_EQ(reply.size(), ("task " + std::to_string(task)).size() + 100000 * (task % 2));
      });
  EXPECT_EQ(seen.size(), 10u);
  EXPECT_EQ(touched, 0);
}

TEST(WorkerProcesses, MoreWorkersThanTasksAndNoTasksAreFine) {
  int replies = 0;
  run_in_worker_processes(4, 1, [](std::size_t) { return std::string("one"); },
                          [&](std::size_t, const std::string& r) { replies += r == "one"; });
  EXPECT_EQ(replies, 1);
  run_in_worker_processes(2, 0, [](std::size_t) { return std::string(); }, [&](std::size_t, const std::string&) { ++replies; });
  EXPECT_EQ(replies, 1);
}

TEST(WorkerProcesses, AnExceptionInAWorkerEndsTheRunWithItsMessage) {
  try {
    run_in_worker_processes(
        2, 6,
        [](std::size_t task) -> std::string {
          if (task == 3) throw std::runtime_error("trial 3 failed: no route");
          return "ok";
        },
        [](std::size_t, const std::string&) {});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "trial 3 failed: no route");
  }
}

TEST(WorkerProcesses, AWorkerThatDiesIsReportedWithTheTaskAndSignal) {
  try {
    run_in_worker_processes(
        2, 4,
        [](std::size_t task) -> std::string {
          if (task == 2) std::raise(SIGKILL);  // killed (a crash, the OOM killer); sanitizers cannot catch it
          return "ok";
        },
        [](std::size_t, const std::string&) {});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("signal " + std::to_string(SIGKILL)), std::string::npos) << what;
    EXPECT_NE(what.find("task 2"), std::string::npos) << what;
    EXPECT_EQ(what.find("process -"), std::string::npos) << what;  // the pid as it was
  }
}

TEST(RunnerWorkers, ProcessesGiveTheRecordsOfThreads) {
  const fs::path dir = fs::temp_directory_path() / ("saferpath_workers_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  PluginRegistry registry{Logger(LogLevel::kOff)};
  const ExperimentDocument doc = load_experiment(
      std::string(SAFERPATH_SOURCE_DIR) + "/configs/experiments/smoke_corridor.yaml", {"trials=3"}, registry);
  RunOptions o;
  o.quiet = true;
  std::ostringstream ignored;
  // Processes first: nothing in this program has started a thread yet.
  o.out_dir = (dir / "processes").string();
  o.jobs = 2;
  o.workers = Workers::kProcesses;
  const RunResult p = run_experiment(doc, registry, o, ignored);
  o.out_dir = (dir / "threads").string();
  o.jobs = 1;
  o.workers = Workers::kThreads;
  const RunResult t = run_experiment(doc, registry, o, ignored);
  EXPECT_EQ(p.trials_run, 6);
  EXPECT_FALSE(test::file_text(dir / "threads" / "trials.jsonl").empty());
  EXPECT_EQ(test::file_text(dir / "processes" / "trials.jsonl"), test::file_text(dir / "threads" / "trials.jsonl"));
  EXPECT_EQ(test::file_text(dir / "processes" / "summary.md").size() > 0, true);
  // Camera-frame figures of the first trial are written by the workers too.
  EXPECT_TRUE(fs::exists(dir / "processes" / "frames" / "saferpath" / "trial_0"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace saferpath::experiment
