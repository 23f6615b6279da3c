// saferpath validate FILE | config dump FILE
#include <iostream>

#include "commands.h"
#include "exit_codes.h"
#include "saferpath/config_validation.h"
#include "saferpath/experiment/experiment_spec.h"
#include "saferpath/pipeline_document.h"

namespace saferpath::cli {
namespace {

std::string one_file(const Arguments& args, const char* command) {
  if (args.positional.size() != 1) throw UsageError(std::string(command) + " takes one FILE");
  return args.positional[0];
}

}  // namespace

// An experiment file has `methods:`; anything else is a pipeline file.
bool is_experiment(const std::string& file) {
  const ConfigNode tree = ConfigLoader().load_file(file);
  return tree.find("methods") != nullptr;
}

int validate(const Arguments& args) {
  const std::string file = one_file(args, "validate");
  PluginRegistry registry(Logger(LogLevel::kWarn));
  if (is_experiment(file)) {
    const experiment::ExperimentDocument doc = experiment::load_experiment(file, args.values("--set"), registry);
    std::cout << file << ": valid experiment '" << doc.spec.name << "'; " << doc.spec.trials << " trials; methods:";
    for (const experiment::MethodSpec& m : doc.spec.methods) std::cout << " " << m.name;
    std::cout << "\n";
    return with_load_failures(registry, kExitOk);
  }
  const PipelineDocument doc = load_pipeline_document(file, args.values("--set"), registry);
  const Parameters& p = doc.parameters.get_section("pipeline");
  std::cout << file << ": valid; robot " << doc.robot.name << "; pipeline " << p.get_plugin("guidance").plugin
            << " -> " << p.get_plugin("mapper").plugin << " -> " << p.get_plugin("refiner").plugin << " -> "
            << p.get_plugin("supervisor").plugin << " -> " << p.get_plugin("tracker").plugin << "\n";
  return with_load_failures(registry, kExitOk);
}

int config_dump(const Arguments& args) {
  const std::string file = one_file(args, "config dump");
  PluginRegistry registry(Logger(LogLevel::kWarn));
  const Parameters resolved =
      is_experiment(file) ? experiment::load_experiment(file, args.values("--set"), registry).parameters
                          : load_pipeline_document(file, args.values("--set"), registry).parameters;
  std::cout << "# resolved from " << file << " (extends expanded, overrides applied, defaults filled)\n"
            << to_yaml(to_config_node(resolved));
  return with_load_failures(registry, kExitOk);
}

}  // namespace saferpath::cli
