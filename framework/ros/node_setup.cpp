// load_node_setup(): the node's private parameters → what it runs (navigation_node.h).
#include <sstream>

#include "saferpath/config_error.h"
#include "saferpath/config_schemas.h"
#include "saferpath/experiment/experiment_spec.h"
#include "saferpath/experiment/trial.h"
#include "saferpath/pipeline_document.h"
#include "saferpath/ros/navigation_node.h"
#include "saferpath/ros/ros_parameters.h"

namespace saferpath::ros1 {
namespace {

// The private parameters that say what to run (docs/ros.md, "Parameters").
ParameterSchema source_schema() {
  ParameterSchema s;
  s.add_string("config", "", "Pipeline file to run (with robot:, pipeline: and optionally ros:)");
  s.add_string("experiment", "", "Experiment file whose method runs instead (simulation over ROS, with the trial's "
                                 "mission: start, goal, prior map)");
  s.add_string("method", "", "The experiment's method (required with ~experiment)");
  s.add_int("trial", 0, "The experiment's trial whose mission is used").range(0, 1000000);
  s.add_enum("seeds", "evaluation", {"evaluation", "tuning"}, "The experiment's seed base");
  s.add_string("topomap", "", "Topological map folder for learned guidance (sets pipeline.guidance.topomap)");
  s.add_check([](const Parameters& p) {
    const bool config = !p.get_string("config").empty(), experiment = !p.get_string("experiment").empty();
    if (config == experiment)
      p.fail("config", config ? "give ~config or ~experiment, not both"
                              : "give ~config (a pipeline file) or ~experiment with ~method");
    if (experiment && p.get_string("method").empty()) p.fail("method", "~experiment needs ~method (a method's name)");
  });
  return s;
}

}  // namespace

NodeSetup load_node_setup(const ros::NodeHandle& private_nh, PluginRegistry& registry) {
  const ParameterSchema sources = source_schema();
  const ParameterSchema& ros_schema = ros_node_schema();
  refuse_unknown_ros_parameters(private_nh, {&sources, &ros_schema}, {"set"});
  // ~set: one string or a list, read apart from the schemas.
  std::vector<std::string> overrides = ros_overrides(private_nh);
  const Parameters source = ros_parameters_section(private_nh, sources, "node");
  if (!source.get_string("topomap").empty())
    overrides.push_back("pipeline.guidance.topomap=" + source.get_string("topomap"));

  NodeSetup setup;
  if (!source.get_string("config").empty()) {
    const std::string& path = source.get_string("config");
    const PipelineDocument doc = load_pipeline_document(
        path, overrides, registry, [&](ConfigNode& tree) { apply_ros_parameters(private_nh, ros_schema, "ros", tree); });
    setup.source = path;
    setup.pipeline = doc.parameters.get_section("pipeline");
    setup.robot = doc.robot;
    setup.seed = doc.seed;
    setup.log_level = doc.log_level;
    setup.settings = ros_node_parameters().read(doc.parameters.get_section("ros"));
    return setup;
  }
  const std::string& path = source.get_string("experiment");
  const auto seeds =
      source.get_enum("seeds") == "tuning" ? experiment::SeedSet::kTuning : experiment::SeedSet::kEvaluation;
  // The method's pipeline gets the overrides under methods.NAME.pipeline (as in the file).
  const std::string& method = source.get_string("method");
  for (std::string& o : overrides)
    if (o.rfind("pipeline.", 0) == 0) o = "methods." + method + "." + o;
  const experiment::ExperimentDocument doc = experiment::load_experiment(path, overrides, registry, seeds);
  const experiment::ExperimentSpec& spec = doc.spec;
  std::size_t index = spec.methods.size();
  std::string names;
  for (std::size_t m = 0; m < spec.methods.size(); ++m) {
    if (spec.methods[m].name == method) index = m;
    names += (names.empty() ? "" : ", ") + spec.methods[m].name;
  }
  if (index == spec.methods.size()) {
    ConfigDiagnostic unknown;
    unknown.location.file = "ROS parameter " + private_nh.resolveName("method");
    unknown.key_path = "method";
    unknown.value = method;
    unknown.rule = "the experiment " + path + " has no such method (methods: " + names + ")";
    throw ConfigError(unknown);
  }
  const int trial = static_cast<int>(source.get_int("trial"));
  setup.source = path + " method " + method + " trial " + std::to_string(trial);
  setup.pipeline = spec.methods[index].pipeline;
  setup.robot = spec.robot;
  setup.seed = experiment::trial_seed(spec.seed, trial);
  setup.mission = experiment::make_trial_world(spec, trial)->mission;
  setup.log_level = doc.log_level;
  setup.settings = ros_node_parameters().read(ros_parameters_section(private_nh, ros_schema, "ros"));
  return setup;
}

}  // namespace saferpath::ros1
