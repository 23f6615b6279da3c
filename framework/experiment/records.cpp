#include "saferpath/experiment/records.h"

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace saferpath::experiment {
namespace {

using nlohmann::json;

json points(const std::vector<Point2>& p) {
  json out = json::array();
  for (const Point2& q : p) out.push_back({q.x, q.y});
  return out;
}

std::vector<Point2> points_from(const json& j) {
  std::vector<Point2> out;
  for (const json& q : j) out.push_back({q.at(0).get<double>(), q.at(1).get<double>()});
  return out;
}

template <class T, class F>
std::vector<T> read_lines(const std::string& path, F parse) {
  std::vector<T> out;
  std::ifstream in(path);
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    if (in.eof()) break;  // no newline after it: the run was killed while writing this line
    try {
      out.push_back(parse(line));
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  return out;
}

}  // namespace

std::string to_json_line(const TrialRecord& r) {
  json j = {{"method", r.method},
            {"trial", r.trial},
            {"seed", r.seed},
            {"success", r.success},
            {"solvable", r.solvable},
            {"outcome", r.outcome},
            {"time", r.time},
            {"last_progress", r.last_progress},
            {"path_length", r.path_length},
            {"collisions", r.collisions},
            {"min_clearance", r.min_clearance},
            {"emergency_activations", r.emergency_activations},
            {"frames", r.frames},
            {"failed_frames", r.failed_frames},
            {"final_pose", {r.final_pose.x, r.final_pose.y, r.final_pose.theta}},
            {"path", points(r.path)},
            {"collision_points", points(r.collision_points)}};
  return j.dump();
}

std::string to_json_line(const TrialTimings& t) {
  json stages = json::object();
  for (std::size_t s = 0; s < kPipelineStageCount; ++s)
    stages[to_string(static_cast<PipelineStage>(s))] = {
        {"count", t.count[s]}, {"p50", t.p50[s]}, {"p99", t.p99[s]}, {"max", t.max[s]}};
  return json{{"method", t.method}, {"trial", t.trial}, {"stages", stages}}.dump();
}

TrialRecord trial_record_from_json(const std::string& line) {
  try {
    const json j = json::parse(line);
    TrialRecord r;
    r.method = j.at("method").get<std::string>();
    r.trial = j.at("trial").get<int>();
    r.seed = j.at("seed").get<std::uint64_t>();
    r.success = j.at("success").get<bool>();
    r.solvable = j.value("solvable", true);  // records written before the field existed
    r.outcome = j.at("outcome").get<std::string>();
    outcome_from_name(r.outcome);  // refuses records of another format
    r.time = j.at("time").get<double>();
    r.last_progress = j.at("last_progress").get<double>();
    r.path_length = j.at("path_length").get<double>();
    r.collisions = j.at("collisions").get<int>();
    r.min_clearance = j.at("min_clearance").get<double>();
    r.emergency_activations = j.at("emergency_activations").get<int>();
    r.frames = j.at("frames").get<int>();
    r.failed_frames = j.at("failed_frames").get<int>();
    const json& f = j.at("final_pose");
    r.final_pose = {f.at(0).get<double>(), f.at(1).get<double>(), f.at(2).get<double>()};
    r.path = points_from(j.at("path"));
    r.collision_points = points_from(j.at("collision_points"));
    return r;
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("bad trial record: ") + e.what());
  }
}

TrialTimings trial_timings_from_json(const std::string& line) {
  try {
    const json j = json::parse(line);
    TrialTimings t;
    t.method = j.at("method").get<std::string>();
    t.trial = j.at("trial").get<int>();
    for (std::size_t s = 0; s < kPipelineStageCount; ++s) {
      const json& st = j.at("stages").at(to_string(static_cast<PipelineStage>(s)));
      t.count[s] = st.at("count").get<std::size_t>();
      t.p50[s] = st.at("p50").get<double>();
      t.p99[s] = st.at("p99").get<double>();
      t.max[s] = st.at("max").get<double>();
    }
    return t;
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("bad timing record: ") + e.what());
  }
}

std::vector<TrialRecord> read_trial_records(const std::string& path) {
  return read_lines<TrialRecord>(path, trial_record_from_json);
}

std::vector<TrialTimings> read_trial_timings(const std::string& path) {
  return read_lines<TrialTimings>(path, trial_timings_from_json);
}

JsonlAppender::JsonlAppender(const std::string& path) : path_(path), out_(path, std::ios::app) {
  if (!out_) throw std::runtime_error("cannot open " + path + " for writing");
}

void JsonlAppender::append(const std::string& line) {
  out_ << line << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("writing " + path_ + " failed");
}

}  // namespace saferpath::experiment
