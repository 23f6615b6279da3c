#include "saferpath/experiment/shards.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "saferpath/experiment/records.h"
#include "saferpath/experiment/shell_words.h"
#include "results_files.h"
#include "results_lock.h"
#include "text_files.h"

namespace saferpath::experiment {
namespace fs = std::filesystem;

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  const auto whole = [](const std::string& s, int& value) {
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
    return !s.empty() && error == std::errc() && end == s.data() + s.size();
  };
  Shard shard;
  if (slash == std::string::npos || !whole(text.substr(0, slash), shard.index) ||
      !whole(text.substr(slash + 1), shard.count))
    throw std::invalid_argument("--shard must be K/N (shard K of N, K from 0), not '" + text + "'");
  if (shard.count < 1 || shard.count > kMaxShards)
    throw std::invalid_argument("--shard " + text + ": N must be in [1, " + std::to_string(kMaxShards) + "]");
  if (shard.index < 0 || shard.index >= shard.count)
    throw std::invalid_argument("--shard " + text + ": K must be in [0, N-1] = [0, " + std::to_string(shard.count - 1) + "]");
  return shard;
}

UnitRange shard_units(std::size_t units, Shard shard) {
  const auto boundary = [&](std::size_t k) { return units * k / static_cast<std::size_t>(shard.count); };
  return {boundary(static_cast<std::size_t>(shard.index)), boundary(static_cast<std::size_t>(shard.index) + 1)};
}

std::string shard_folder(const std::string& out_dir, int index) {
  return (fs::path(out_dir) / "shards" / std::to_string(index)).string();
}

namespace {

// One shard folder as the merge reads it.
struct ShardFolder {
  int index = 0;
  fs::path folder;
  nlohmann::json manifest;
  std::string config;
  std::vector<TrialRecord> records;
  std::vector<TrialTimings> timings;
};

nlohmann::json read_manifest(const fs::path& file) {
  try {
    return nlohmann::json::parse(read_text_file(file));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("cannot merge: " + file.string() + " is not a readable manifest: " + e.what());
  }
}

// The command that runs (or finishes) shard `index` into `out`, as its siblings were run.
std::string shard_command(const nlohmann::json& manifest, int index, int count, const std::string& out) {
  std::string command = "saferpath run " + shell_word(manifest.value("experiment_file", std::string("EXPERIMENT")));
  if (manifest.value("seed_set", std::string("evaluation")) == "tuning") command += " --seeds tuning";
  command += " --trials " + std::to_string(manifest.value("trials", 0));
  for (const auto& s : manifest.value("overrides", nlohmann::json::array())) command += " --set " + shell_word(s.get<std::string>());
  return command + " --shard " + std::to_string(index) + "/" + std::to_string(count) + " --out " + shell_word(out) +
         " --resume";
}

// The first line where two texts differ, for a config mismatch message.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream x(a), y(b);
  std::string line_a, line_b;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(x, line_a)), more_b = static_cast<bool>(std::getline(y, line_b));
    if (!more_a && !more_b) return "";
    if (!more_a || !more_b || line_a != line_b)
      return "line " + std::to_string(line) + ": '" + (more_a ? line_a : "<end>") + "' vs '" + (more_b ? line_b : "<end>") + "'";
  }
}

// Refuses shards that did not all run the same thing, naming the first field that differs.
void check_same_run(const std::vector<ShardFolder>& shards) {
  const ShardFolder& first = shards.front();
  for (const ShardFolder& s : shards) {
    const std::string which = "shard " + std::to_string(s.index) + " and shard " + std::to_string(first.index);
    if (s.config != first.config)
      throw std::runtime_error("cannot merge: " + which + " ran different configurations (config.yaml, " +
                               first_difference(s.config, first.config) + "): re-run the odd shard with the others' configuration");
    for (const char* field : {"trials", "seed_set", "seed", "saferpath_version", "git_revision"})
      if (s.manifest.value(field, nlohmann::json()) != first.manifest.value(field, nlohmann::json()))
        throw std::runtime_error("cannot merge: " + which + " differ in " + field + " (" +
                                 s.manifest.value(field, nlohmann::json()).dump() + " vs " +
                                 first.manifest.value(field, nlohmann::json()).dump() + ")");
    const nlohmann::json& libraries = s.manifest.value("plugin_libraries", nlohmann::json::array());
    const nlohmann::json& reference = first.manifest.value("plugin_libraries", nlohmann::json::array());
    if (libraries != reference) {
      std::string detail = "the lists differ";
      for (const auto& library : libraries)
        if (std::find(reference.begin(), reference.end(), library) == reference.end())
          detail = library.value("path", std::string("?")) + " (sha256 " + library.value("sha256", std::string("?")) +
                   ") is not among shard " + std::to_string(first.index) + "'s";
      throw std::runtime_error("cannot merge: " + which + " ran different plugin libraries: " + detail);
    }
  }
}

}  // namespace

MergeResult merge_shards(const std::string& out_dir, PluginRegistry& registry, bool figures, std::ostream& progress) {
  const fs::path out(out_dir), shards_dir = out / "shards";
  if (!fs::is_directory(shards_dir))
    throw std::runtime_error("cannot merge: " + shards_dir.string() + " does not exist (run shards with --shard K/N --out " +
                             out.string() + ")");
  const ResultsLock lock(out);
  if (fs::exists(out / "manifest.json") && !read_manifest(out / "manifest.json").contains("merged_shards"))
    throw std::runtime_error("cannot merge into " + out.string() +
                             ": it holds the results of an unsharded run (its manifest.json lists no shards)");

  // Every folder under shards/ must be a finished shard of the same count.
  std::map<int, fs::path> folders;
  for (const fs::directory_entry& e : fs::directory_iterator(shards_dir)) {
    int index = -1;
    const std::string name = e.path().filename().string();
    const auto [end, error] = std::from_chars(name.data(), name.data() + name.size(), index);
    if (!e.is_directory() || error != std::errc() || end != name.data() + name.size() || index < 0)
      throw std::runtime_error("cannot merge: " + e.path().string() + " is not a shard folder (shards/<K>)");
    folders[index] = e.path();
  }
  std::optional<nlohmann::json> reference;
  for (const auto& [index, folder] : folders)
    if (fs::exists(folder / "manifest.json")) {
      reference = read_manifest(folder / "manifest.json");
      break;
    }
  if (!reference) throw std::runtime_error("cannot merge: no shard under " + shards_dir.string() + " has finished (manifest.json)");
  const int count = reference->value("/shard/count"_json_pointer, 0);
  if (count < 1) throw std::runtime_error("cannot merge: a manifest under " + shards_dir.string() + " names no shard count");

  std::vector<ShardFolder> shards;
  for (int k = 0; k < count; ++k) {
    const auto found = folders.find(k);
    if (found == folders.end() || !fs::exists(found->second / "manifest.json")) {
      const std::size_t recorded = found == folders.end() ? 0 : read_trial_records((found->second / "trials.jsonl").string()).size();
      throw std::runtime_error("cannot merge: shard " + std::to_string(k) + " of " + std::to_string(count) +
                               (found == folders.end() ? " is missing (" + shard_folder(out_dir, k) + ")"
                                                       : " has not finished (" + std::to_string(recorded) +
                                                             " units recorded, no manifest.json)") +
                               "; run it with:\n  " + shard_command(*reference, k, count, out.string()));
    }
    ShardFolder s;
    s.index = k;
    s.folder = found->second;
    const ResultsLock shard_lock(s.folder);  // no shard run still writing it
    s.manifest = read_manifest(s.folder / "manifest.json");
    const int its_count = s.manifest.value("/shard/count"_json_pointer, 0);
    const int its_index = s.manifest.value("/shard/index"_json_pointer, -1);
    if (its_count != count || its_index != k)
      throw std::runtime_error("cannot merge: " + s.folder.string() + " holds shard " + std::to_string(its_index) + "/" +
                               std::to_string(its_count) + ", not " + std::to_string(k) + "/" + std::to_string(count) +
                               ": every shard of one merge must be of the same count");
    s.config = read_text_file(s.folder / "config.yaml");
    s.records = read_trial_records((s.folder / "trials.jsonl").string());
    s.timings = read_trial_timings((s.folder / "timings.jsonl").string());
    shards.push_back(std::move(s));
  }
  for (const auto& [index, folder] : folders)
    if (index >= count)
      throw std::runtime_error("cannot merge: " + folder.string() + " is beyond the " + std::to_string(count) +
                               " shards the others were run as (remove it, or run all shards with one count)");
  check_same_run(shards);

  // The experiment as the shards resolved it.
  const ShardFolder& first = shards.front();
  const SeedSet seeds = first.manifest.value("seed_set", std::string("evaluation")) == "tuning" ? SeedSet::kTuning : SeedSet::kEvaluation;
  ExperimentDocument doc = load_experiment((first.folder / "config.yaml").string(), {}, registry, seeds);
  doc.spec.trials = first.manifest.value("trials", doc.spec.trials);
  doc.path = first.manifest.value("experiment_file", doc.path);
  doc.spec.overrides = first.manifest.value("overrides", std::vector<std::string>{});
  const ExperimentSpec& spec = doc.spec;
  if (results_config_text(doc, spec) != first.config)
    throw std::runtime_error("cannot merge: " + (first.folder / "config.yaml").string() +
                             " does not load back into the same configuration with this saferpath build");

  // Every unit exactly once, from the shard it belongs to.
  const std::size_t methods = spec.methods.size();
  const std::size_t units = static_cast<std::size_t>(spec.trials) * methods;
  std::map<std::string, std::size_t> method_index;
  for (std::size_t m = 0; m < methods; ++m) method_index[spec.methods[m].name] = m;
  std::vector<int> owner(units, -1);
  std::vector<TrialRecord> records;
  std::vector<TrialTimings> timings;
  for (const ShardFolder& s : shards) {
    const UnitRange range = shard_units(units, {s.index, count});
    for (std::size_t i = 0; i < s.records.size(); ++i) {
      const TrialRecord& r = s.records[i];
      const auto m = method_index.find(r.method);
      const std::string what = "trial " + std::to_string(r.trial) + " of method " + r.method;
      if (m == method_index.end() || r.trial < 0 || r.trial >= spec.trials)
        throw std::runtime_error("cannot merge: " + (s.folder / "trials.jsonl").string() + " record " + std::to_string(i + 1) +
                                 " (" + what + ") is not a unit of the experiment");
      const std::size_t unit = static_cast<std::size_t>(r.trial) * methods + m->second;
      if (owner[unit] >= 0)
        throw std::runtime_error("cannot merge: " + what + " is recorded twice (shard " + std::to_string(owner[unit]) +
                                 " and shard " + std::to_string(s.index) + ", record " + std::to_string(i + 1) +
                                 "): keep the record in the shard it belongs to");
      if (!range.contains(unit))
        throw std::runtime_error("cannot merge: shard " + std::to_string(s.index) + " holds " + what +
                                 ", which is not one of its units");
      owner[unit] = s.index;
      records.push_back(r);
    }
    timings.insert(timings.end(), s.timings.begin(), s.timings.end());
  }
  for (std::size_t u = 0; u < units; ++u)
    if (owner[u] < 0) {
      const int belongs = [&] {
        for (const ShardFolder& s : shards)
          if (shard_units(units, {s.index, count}).contains(u)) return s.index;
        return 0;
      }();
      throw std::runtime_error("cannot merge: trial " + std::to_string(u / methods) + " of method " +
                               spec.methods[u % methods].name + " (shard " + std::to_string(belongs) +
                               ") is missing; finish that shard with:\n  " +
                               shard_command(first.manifest, belongs, count, out.string()));
    }

  sort_canonically(spec, records, timings);
  progress << "merging " << count << " shards: " << units << " units of " << spec.name << "\n";
  write_record_files(out, records, timings);
  write_text_file(out / "config.yaml", first.config);
  if (figures)
    for (const ShardFolder& s : shards)
      if (fs::is_directory(s.folder / "frames"))
        fs::copy(s.folder / "frames", out / "frames", fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  nlohmann::json manifest = first.manifest;
  manifest.erase("shard");
  manifest["jobs"] = nullptr;  // each shard's are in merged_shards
  manifest["merged_shards"] = nlohmann::json::array();
  for (const ShardFolder& s : shards)
    manifest["merged_shards"].push_back({{"index", s.index},
                                         {"units", s.manifest.value("/shard/units"_json_pointer, 0)},
                                         {"jobs", s.manifest.value("jobs", 0)},
                                         {"workers", s.manifest.value("workers", std::string())},
                                         {"host_threads", s.manifest.value("host_threads", 0)}});
  MergeResult result;
  result.shards = count;
  result.units = units;
  result.experiment = spec.name;
  result.summaries = write_summary_files(spec, records, timings, out, figures, manifest);
  result.summary_markdown = summary_markdown(spec, result.summaries);
  return result;
}

}  // namespace saferpath::experiment
