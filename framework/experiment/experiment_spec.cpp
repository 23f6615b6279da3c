#include "saferpath/experiment/experiment_spec.h"

#include <cmath>

#include "saferpath/config_schemas.h"
#include "saferpath/config_validation.h"
#include "saferpath/experiment/sweep.h"
#include "saferpath/pipeline_document.h"
#include "saferpath/sim/world_schema.h"

namespace saferpath::experiment {

ParameterSchema timing_schema() {
  ParameterSchema timing;
  timing.add_double("frame_rate", 2.0, "Camera frames per second (official RATE = 2)").unit("Hz").range(0.01, 1000);
  timing.add_double("control_rate", 10.0, "Tracker ticks per second").unit("Hz").range(0.01, 10000);
  timing.add_double("physics_rate", 100.0, "Simulation steps per second").unit("Hz").range(0.01, 100000);
  return timing;
}

ParameterSchema method_schema() {
  ParameterSchema method;
  method.add_string("label", "", "Name shown in tables (default: the method's key)");
  method.add_section("pipeline", pipeline_schema(), "The method's pipeline").required();
  method.add_section("latency", sim::latency_schema(), "When the method's commands take effect");
  return method;
}

MethodSpec method_from_parameters(const std::string& name, const Parameters& method) {
  MethodSpec ms;
  ms.name = name;
  ms.label = method.get_string("label").empty() ? name : method.get_string("label");
  ms.pipeline = method.get_section("pipeline");
  ms.latency = sim::LatencyModel::from_parameters(method.get_section("latency"));
  return ms;
}

void read_timing(const Parameters& timing, ExperimentSpec& s) {
  s.frame_rate = timing.get_double("frame_rate");
  s.control_rate = timing.get_double("control_rate");
  s.physics_rate = timing.get_double("physics_rate");
  if (s.control_rate < s.frame_rate) timing.fail("control_rate", "must be >= frame_rate");
  if (s.physics_rate < s.control_rate) timing.fail("physics_rate", "must be >= control_rate");
}

ParameterSchema experiment_schema() {
  ParameterSchema mission;
  mission.add_doubles("start", {0.0, 0.0, 0.0}, "Start pose [x, y, theta] in the world").length(3, 3);
  mission.add_optional(ParamType::kDoubles, "goal", "Goal position [x, y] (required for success: goal)").length(2, 2);
  mission.add_double("goal_tolerance", 0.3, "Success radius around the goal").unit("m").greater_than(0);
  mission.add_enum("success", "goal", {"goal", "leave_region"},
                   "goal: reach the goal; leave_region: leave `region` (exploration)");
  mission.add_optional(ParamType::kDoubles, "region", "Region [x_min, y_min, x_max, y_max] for success: leave_region")
      
      .length(4, 4);
  mission.add_double("stuck_time", 20.0,
                     "A failed trial whose robot made no progress towards success for this long before the end "
                     "is `stuck` (or `collision` when a contact began in that time)")
      .unit("s")
      .greater_than(0);
  mission.add_double("progress_distance", 0.1,
                     "Progress: the robot comes this much closer to success (the goal, or the region's edge) "
                     "than ever before")
      .unit("m")
      .greater_than(0);

  const ParameterSchema timing = timing_schema();
  const ParameterSchema method = method_schema();

  ParameterSchema topomap;
  topomap.add_section("recorder", method, "The expert that drives the prior layer (route guidance and the MPC)")
      .required();
  topomap.add_enum("every", "distance", {"distance", "time"},
                   "distance: a node every `spacing` metres of travel; time: every `period` seconds (upstream "
                   "create_topomap.py)");
  topomap.add_double("spacing", 0.5, "Travel between nodes (every: distance)").unit("m").range(0.01, 100.0);
  topomap.add_double("period", 1.0, "Time between nodes (every: time)").unit("s").range(0.01, 3600.0);
  topomap.add_optional(ParamType::kDouble, "goal_tolerance",
                     "The recorder's success radius; not set = the mission's goal_tolerance. The goal node is the "
                     "last frame before the recorder stops, so a smaller radius puts it nearer the goal")
      .unit("m")
      .range(0.01, 10.0)
      ;

  ParameterSchema outputs;
  outputs.add_bool("paths_figure", true, "Top-down map of every method's trials (paths_<method>.png)");
  outputs.add_int("frames_first_trial", 0, "Camera-frame figures: first trial recorded").at_least(0);
  outputs.add_int("frames_trials", 1, "Camera-frame figures: how many trials from frames_first_trial (0 = none)")
      .at_least(0);
  outputs.add_int("frames_every", 4, "Camera-frame figures: every n-th camera frame").at_least(1);
  outputs.add_int("frames_max", 40, "Camera-frame figures: at most this many images per method and trial").at_least(0);
  outputs.add_bool("video", false, "Also every camera frame of the recorded trials as an MJPG video (.avi)");

  ParameterSchema s;
  s.add_string("name", "", "Experiment name (results folder and table titles)").required();
  s.add_string("description", "", "What the experiment reproduces");
  s.add_strings("plugin_paths", {}, "Extra folders searched for plugin libraries (relative to this file)");
  s.add_int("seed", 0, "Evaluation seed base: trial i uses derive_seed(seed, \"trial/i\"); reported tables")
      .range(0, 9007199254740992.0);
  s.add_optional(ParamType::kInt, "tuning_seed",
            "Tuning seed base (`run --seeds tuning`): the trials parameters are chosen on; must differ from seed")
      
      .range(0, 9007199254740992.0);
  s.add_int("trials", 50, "Trials per method (paired: trial i is the same world for every method)").range(1, 100000);
  s.add_double("time_limit", 60.0, "Simulated time per trial").unit("s").greater_than(0).at_most(86400.0);
  s.add_enum("log_level", "warn", {"debug", "info", "warn", "error", "off"}, "Least severe message logged");
  s.add_string("guidance_note", "", "Which guidance produced the results; printed under every table").required();
  s.add_section("timing", timing, "Rates of the camera, the tracker and the physics");
  s.add_section("robot", robot_schema(), "The robot (usually `extends: ../../robots/NAME.yaml`)").required();
  s.add_section("scene", sim::world_schema(), "The world (usually `extends: ../../scenes/NAME.yaml`)").required();
  s.add_section("mission", mission, "Start, goal and the success rule");
  s.add_section_map("methods", method, "The methods compared, by name").required();
  s.add_section("topomap", topomap,
                "Record each trial's topological map on its prior layer (docs/experiments.md, \"Topological maps\")")
      .optional();
  s.add_section("outputs", outputs, "Figures written beside the results (docs/experiments.md)");
  return s;
}

const char* to_string(SeedSet set) { return set == SeedSet::kTuning ? "tuning" : "evaluation"; }

ExperimentDocument load_experiment(const std::string& path, const std::vector<std::string>& overrides,
                                   PluginRegistry& registry, SeedSet seeds) {
  ExperimentDocument doc;
  doc.path = path;
  ValidatedDocument loaded = load_validated_document(path, overrides, registry, experiment_schema(), expand_sweep);
  doc.tree = std::move(loaded.tree);
  doc.parameters = std::move(loaded.parameters);
  const Parameters& p = doc.parameters;
  ExperimentSpec& s = doc.spec;
  s.name = p.get_string("name");
  s.description = p.get_string("description");
  s.overrides = overrides;
  s.evaluation_seed = static_cast<std::uint64_t>(p.get_int("seed"));
  s.has_tuning_seed = p.has("tuning_seed");
  if (s.has_tuning_seed) {
    s.tuning_seed = static_cast<std::uint64_t>(p.get_int("tuning_seed"));
    if (s.tuning_seed == s.evaluation_seed) p.fail("tuning_seed", "must differ from seed (the evaluation seeds)");
  }
  if (seeds == SeedSet::kTuning && !s.has_tuning_seed)
    p.fail("tuning_seed", "is required to run on the tuning seeds (--seeds tuning)");
  s.seed_set = seeds;
  s.seed = seeds == SeedSet::kTuning ? s.tuning_seed : s.evaluation_seed;
  s.trials = static_cast<int>(p.get_int("trials"));
  s.time_limit = p.get_double("time_limit");
  s.guidance_note = p.get_string("guidance_note");
  read_timing(p.get_section("timing"), s);
  const Parameters& outputs = p.get_section("outputs");
  s.paths_figure = outputs.get_bool("paths_figure");
  s.frames.first_trial = static_cast<int>(outputs.get_int("frames_first_trial"));
  s.frames.trials = static_cast<int>(outputs.get_int("frames_trials"));
  s.frames.every = static_cast<int>(outputs.get_int("frames_every"));
  s.frames.max_frames = static_cast<int>(outputs.get_int("frames_max"));
  s.frames.video = outputs.get_bool("video");
  s.robot = RobotDescription::from_parameters(p.get_section("robot"));
  s.scene = p.get_section("scene");

  const Parameters& m = p.get_section("mission");
  const std::vector<double>& start = m.get_doubles("start");
  s.start = {start[0], start[1], start[2]};
  s.goal_tolerance = m.get_double("goal_tolerance");
  s.stuck_time = m.get_double("stuck_time");
  s.progress_distance = m.get_double("progress_distance");
  s.success = m.get_enum("success") == "goal" ? SuccessRule::kReachGoal : SuccessRule::kLeaveRegion;
  if (m.has("goal")) {
    s.has_goal = true;
    s.goal = {m.get_doubles("goal")[0], m.get_doubles("goal")[1]};
  }
  if (s.success == SuccessRule::kReachGoal && !s.has_goal) m.fail("goal", "is required when success is goal");
  if (s.success == SuccessRule::kLeaveRegion) {
    if (!m.has("region")) m.fail("region", "is required when success is leave_region");
    const std::vector<double>& r = m.get_doubles("region");
    if (!(r[0] < r[2] && r[1] < r[3])) m.fail("region", "must be [x_min, y_min, x_max, y_max] with min < max");
    s.region = {{r[0], r[1]}, {r[2], r[3]}};
  }

  for (const auto& [name, method] : p.get_section_map("methods")) s.methods.push_back(method_from_parameters(name, method));
  s.has_topomap = p.has("topomap");
  if (s.has_topomap) {
    const Parameters& t = p.get_section("topomap");
    s.topomap.recorder = method_from_parameters("topomap_recorder", t.get_section("recorder"));
    s.topomap.recorder_yaml = to_yaml(to_config_node(t.get_section("recorder")));
    s.topomap.every = t.get_enum("every") == "time" ? TopomapSpec::Every::kTime : TopomapSpec::Every::kDistance;
    s.topomap.spacing = t.get_double("spacing");
    s.topomap.period = t.get_double("period");
    if (t.has("goal_tolerance")) s.topomap.goal_tolerance = t.get_double("goal_tolerance");
  }
  if (s.methods.empty()) p.fail("methods", "must name at least one method");
  doc.log_level = parse_log_level(p.get_enum("log_level"));
  return doc;
}

}  // namespace saferpath::experiment
