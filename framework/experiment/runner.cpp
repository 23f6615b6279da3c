#include "saferpath/experiment/runner.h"

#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>

#include "saferpath/config_validation.h"
#include "saferpath/experiment/figures.h"
#include "saferpath/experiment/shards.h"
#include "saferpath/experiment/progress_line.h"
#include "saferpath/experiment/records.h"
#include "saferpath/experiment/topomap_recording.h"
#include "results_files.h"
#include "results_lock.h"
#include "text_files.h"
#include "worker_processes.h"

namespace saferpath::experiment {
namespace fs = std::filesystem;
namespace {


struct Task {
  int trial;
  std::size_t method;
};

// Refuses a results folder whose records cannot be resumed into `spec`: one (method, trial)
// recorded twice (two runs wrote the folder at once), or trials past the ones asked for
// (`--trials` below the folder's count would summarise fewer than it holds).
// In a shard's folder, a record of a unit of another shard (a run with another shard count) is
// refused too.
void check_resumable(const std::vector<TrialRecord>& records, const ExperimentSpec& spec, const fs::path& file,
                     const std::optional<Shard>& shard) {
  std::map<std::pair<std::string, int>, std::size_t> seen;
  std::map<std::string, std::size_t> method_index;
  for (std::size_t m = 0; m < spec.methods.size(); ++m) method_index[spec.methods[m].name] = m;
  const std::size_t units = static_cast<std::size_t>(spec.trials) * spec.methods.size();
  int highest = -1;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const TrialRecord& r = records[i];
    if (shard) {
      const auto m = method_index.find(r.method);
      const std::size_t unit = static_cast<std::size_t>(r.trial) * spec.methods.size() + (m == method_index.end() ? 0 : m->second);
      if (m == method_index.end() || r.trial < 0 || !shard_units(units, *shard).contains(unit))
        throw std::runtime_error("cannot resume: " + file.string() + " record " + std::to_string(i + 1) + " (trial " +
                                 std::to_string(r.trial) + ", method " + r.method + ") is not a unit of shard " +
                                 std::to_string(shard->index) + "/" + std::to_string(shard->count) +
                                 ": the folder was run with another shard count, trial count or method list; "
                                 "run the shard into an empty folder");
    }
    const auto [it, fresh] = seen.emplace(std::make_pair(r.method, r.trial), i + 1);
    if (!fresh)
      throw std::runtime_error("cannot resume: " + file.string() + " holds trial " + std::to_string(r.trial) +
                               " of method " + r.method + " twice (records " + std::to_string(it->second) + " and " +
                               std::to_string(i + 1) +
                               "): two runs wrote this folder at once; keep one record of each, or run anew");
    highest = std::max(highest, r.trial);
  }
  if (highest >= spec.trials)
    throw std::runtime_error("cannot resume: " + file.string() + " holds trials up to " + std::to_string(highest) +
                             ", more than the " + std::to_string(spec.trials) +
                             " asked for; resume with --trials " + std::to_string(highest + 1) +
                             " or more (or without --trials)");
}

}  // namespace

RunResult run_experiment(const ExperimentDocument& doc, const PluginRegistry& registry, const RunOptions& options,
                         std::ostream& progress) {
  ExperimentSpec spec = doc.spec;
  if (options.trials) spec.trials = *options.trials;
  const fs::path out = options.shard ? fs::path(shard_folder(options.out_dir, options.shard->index)) : fs::path(options.out_dir);
  if (spec.has_topomap) spec.topomap.cache_dir = (out / "topomaps").string();
  fs::create_directories(out);
  const ResultsLock lock(out);  // one run per folder at a time
  const fs::path trials_path = out / "trials.jsonl", timings_path = out / "timings.jsonl";
  const std::string config = results_config_text(doc, spec);

  // Resume only into a folder of the same configuration.
  std::vector<TrialRecord> records;
  std::vector<TrialTimings> timings;
  if (fs::exists(trials_path) && fs::file_size(trials_path) > 0) {
    if (!options.resume)
      throw std::runtime_error(out.string() + " already holds results; use --resume to finish them or another --out");
    if (read_text_file(out / "config.yaml") != config)
      throw std::runtime_error("cannot resume: " + (out / "config.yaml").string() +
                               " differs from this experiment's resolved configuration");
    records = read_trial_records(trials_path.string());
    timings = read_trial_timings(timings_path.string());
    check_resumable(records, spec, trials_path, options.shard);
    // Drop whatever a killed run left half-written: rewrite both files with the complete records.
    write_record_files(out, records, timings);
  }
  write_text_file(out / "config.yaml", config);
  // A shard's manifest says it finished: gone until this run has.
  if (options.shard) fs::remove(out / "manifest.json");

  std::set<std::pair<std::string, int>> done;
  for (const TrialRecord& r : records) done.insert({r.method, r.trial});
  // A shard runs its range of the (trial, method) units, trial-major.
  const std::size_t unit_count = static_cast<std::size_t>(spec.trials) * spec.methods.size();
  const UnitRange units = options.shard ? shard_units(unit_count, *options.shard) : UnitRange{0, unit_count};
  std::vector<Task> tasks;
  for (int t = 0; t < spec.trials; ++t)
    for (std::size_t m = 0; m < spec.methods.size(); ++m)
      if (units.contains(static_cast<std::size_t>(t) * spec.methods.size() + m) && !done.count({spec.methods[m].name, t}))
        tasks.push_back({t, m});

  RunResult result;
  result.trials_resumed = static_cast<int>(records.size());
  result.trials_total = static_cast<int>(units.last - units.first);
  const auto stopping = [&] { return options.stop_requested && options.stop_requested(); };
  JsonlAppender trial_file(trials_path.string()), timing_file(timings_path.string());
  Logger logger(doc.log_level);

  std::mutex mutex;
  std::vector<std::optional<TrialResult>> finished(tasks.size());
  // The world, mission (one prior map object, so route plans are shared) and solvability of a
  // trial: built once, by whichever worker needs it first, and released when the trial's last
  // pending method has finished.
  const std::size_t trial_count = static_cast<std::size_t>(spec.trials);
  std::vector<std::once_flag> world_once(trial_count);
  std::vector<std::shared_ptr<const TrialWorld>> worlds(trial_count);
  std::vector<int> pending(trial_count, 0);
  for (const Task& task : tasks) ++pending[static_cast<std::size_t>(task.trial)];
  std::size_t written = 0;
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::map<std::string, std::pair<int, int>> tally;  // method -> (successes, trials) so far
  for (const TrialRecord& r : records) {
    tally[r.method].first += r.success ? 1 : 0;
    tally[r.method].second += 1;
  }
  const auto start = std::chrono::steady_clock::now();
  auto last_report = start;

  // Methods finished per trial (resumed ones included): a trial is done when all are.
  std::vector<int> methods_done(trial_count, 0);
  std::vector<int> methods_in_run(trial_count, 0);  // this run's units (a shard's) of each trial
  for (std::size_t u = units.first; u < units.last; ++u) ++methods_in_run[u / spec.methods.size()];
  for (const TrialRecord& r : records)
    if (r.trial >= 0 && static_cast<std::size_t>(r.trial) < trial_count) ++methods_done[static_cast<std::size_t>(r.trial)];
  std::size_t last_width = 0;
  const auto report = [&](bool final_line) {
    if (options.quiet) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double fraction = tasks.empty() ? 1.0 : static_cast<double>(written) / tasks.size();
    const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0.0;
    int trials_done = 0, trials_in_run = 0;
    for (std::size_t t = 0; t < trial_count; ++t) {
      trials_in_run += methods_in_run[t] > 0 ? 1 : 0;
      trials_done += methods_in_run[t] > 0 && methods_done[t] == methods_in_run[t] ? 1 : 0;
    }
    std::vector<MethodProgress> methods;
    for (const MethodSpec& m : spec.methods) methods.push_back({m.name, tally[m.name].first, tally[m.name].second});
    const std::string line = progress_line(trials_done, trials_in_run, elapsed, eta, written > 0, methods);
    if (options.progress_bar) {
      // Redrawn in place: blank what a longer previous line left.
      progress << "\r" << line << std::string(last_width > line.size() ? last_width - line.size() : 0, ' ')
               << (final_line ? "\n" : "") << std::flush;
      last_width = line.size();
    } else {
      progress << line << "\n" << std::flush;
    }
  };

  // One (method, trial) pair, with the trial's shared world (built by the first of its methods).
  const auto run_task = [&](std::size_t i) {
    const Task& task = tasks[i];
    FrameObserver observer;
    std::optional<FrameFigureWriter> figures;
    if (options.figures && task.trial >= spec.frames.first_trial && task.trial < spec.frames.first_trial + spec.frames.trials) {
      figures.emplace(spec, (out / "frames" / spec.methods[task.method].name / ("trial_" + std::to_string(task.trial))).string());
      observer = figures->observer();
    }
    const std::size_t t = static_cast<std::size_t>(task.trial);
    std::shared_ptr<const TrialWorld> world;
    std::call_once(world_once[t], [&] {
      std::shared_ptr<const TrialWorld> built = make_trial_world(spec, task.trial);
      if (spec.has_topomap) built = with_recorded_topomap(spec, std::move(built), registry, logger);
      std::lock_guard<std::mutex> lock(mutex);
      worlds[t] = std::move(built);
    });
    {
      std::lock_guard<std::mutex> lock(mutex);
      world = worlds[t];
    }
    TrialResult r = run_trial(spec, task.method, task.trial, registry, logger, observer, world);
    if (figures) figures->finish();  // the trial's last frames: how it ended
    world.reset();
    std::lock_guard<std::mutex> lock(mutex);
    if (--pending[t] == 0) worlds[t].reset();
    return r;
  };
  // Keeps a finished pair and writes the finished prefix in task order (the files do not
  // depend on the job count or the workers). Called with `mutex` held.
  const auto finish = [&](std::size_t i, TrialResult r) {
    finished[i] = std::move(r);
    while (written < tasks.size() && finished[written]) {
      const TrialResult& w = *finished[written];
      trial_file.append(to_json_line(w.record));
      timing_file.append(to_json_line(w.timings));
      tally[w.record.method].first += w.record.success ? 1 : 0;
      tally[w.record.method].second += 1;
      ++methods_done[static_cast<std::size_t>(w.record.trial)];
      records.push_back(w.record);
      timings.push_back(w.timings);
      finished[written].reset();
      ++written;
      ++result.trials_run;
    }
    const auto now = std::chrono::steady_clock::now();
    if (options.progress_bar || now - last_report > std::chrono::seconds(5) || written == tasks.size()) {
      report(written == tasks.size());
      last_report = now;
    }
  };

  const int jobs = std::max(1, options.jobs);
  if (options.workers == Workers::kProcesses) {
    // A unit of work is a whole trial (its pending methods, in order): the methods share the
    // trial's world and route plan inside one worker.
    std::vector<std::vector<std::size_t>> units;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      if (units.empty() || tasks[units.back().front()].trial != tasks[i].trial) units.emplace_back();
      units.back().push_back(i);
    }
    const auto work = [&](std::size_t unit) {
      cv::setNumThreads(1);  // one core per worker process
      std::string reply;
      for (std::size_t i : units[unit]) {
        TrialResult r;
        try {
          r = run_task(i);
        } catch (const std::exception& e) {  // reaches the caller as text: say where it happened
          throw std::runtime_error("trial " + std::to_string(tasks[i].trial) + ", method " +
                                   spec.methods[tasks[i].method].name + ": " + e.what());
        }
        reply += to_json_line(r.record) + "\n" + to_json_line(r.timings) + "\n";
      }
      return reply;
    };
    const bool completed = run_in_worker_processes(jobs, units.size(), work, [&](std::size_t unit, const std::string& reply) {
      std::istringstream lines(reply);
      for (std::size_t i : units[unit]) {
        std::string record_line, timing_line;
        std::getline(lines, record_line);
        std::getline(lines, timing_line);
        TrialResult r{trial_record_from_json(record_line), trial_timings_from_json(timing_line)};
        std::lock_guard<std::mutex> lock(mutex);
        finish(i, std::move(r));
      }
    }, [&](std::size_t unit) { return "trial " + std::to_string(tasks[units[unit].front()].trial); }, stopping);
    result.interrupted = !completed;
  } else {
    const auto worker = [&] {
      while (true) {
        const std::size_t i = next.fetch_add(1);
        if (i >= tasks.size()) return;
        {
          std::lock_guard<std::mutex> lock(mutex);
          if (failure) return;
          if (stopping()) {
            result.interrupted = true;
            return;
          }
        }
        try {
          TrialResult r = run_task(i);
          std::lock_guard<std::mutex> lock(mutex);
          finish(i, std::move(r));
        } catch (...) {
          std::lock_guard<std::mutex> lock(mutex);
          if (!failure) failure = std::current_exception();
          return;
        }
      }
    };
    std::vector<std::thread> threads;
    for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
    for (std::thread& t : threads) t.join();
  }
  if (failure) std::rethrow_exception(failure);
  if (result.interrupted) {
    // Nothing finished is lost: the pairs done after the written prefix go out too (out of
    // order; the resumed run puts every record back in order).
    for (std::size_t i = written; i < tasks.size(); ++i)
      if (finished[i]) {
        trial_file.append(to_json_line(finished[i]->record));
        timing_file.append(to_json_line(finished[i]->timings));
        ++result.trials_run;
      }
    return result;
  }
  if (result.trials_resumed > 0) {
    sort_canonically(spec, records, timings);
    write_record_files(out, records, timings);
  }
  nlohmann::json manifest =
      results_manifest(doc, spec, options.plugin_libraries, jobs, options.workers == Workers::kProcesses);
  if (options.shard) {
    // No summary of a part: `saferpath merge` writes it for the whole. The manifest marks the
    // shard finished and says which units it holds.
    manifest["shard"] = {{"index", options.shard->index}, {"count", options.shard->count},
                         {"first_unit", units.first}, {"last_unit", units.last}, {"units", units.last - units.first}};
    write_text_file(out / "manifest.json", manifest.dump(2) + "\n");
    return result;
  }
  result.summaries = write_summary_files(spec, records, timings, out, options.figures, manifest);
  return result;
}

}  // namespace saferpath::experiment
