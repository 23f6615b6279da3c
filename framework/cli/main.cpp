// The saferpath command line tool. See docs/cli.md for commands and exit codes.
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "commands.h"
#include "exit_codes.h"
#include "saferpath/config_error.h"
#include "saferpath/plugin_registry.h"
#include "saferpath/version.h"

namespace {

constexpr const char* kUsage = R"(usage: saferpath COMMAND [ARGS]

commands:
  plugins list [--config FILE]      list the plugins found on the plugin path (and FILE's plugin_paths)
  plugins describe NAME [--interface KIND] [--config FILE]
                                    show a plugin's parameters (defaults, units, bounds)
  validate FILE [--set k=v ...]     check a pipeline file; every problem with file:line:column
  config dump FILE [--set k=v ...]  print the resolved config (extends expanded, defaults filled)
  config reference                  print the configuration reference (docs/configuration.md)
  dry-run FILE [--frames N] [--frame-rate HZ] [--control-rate HZ] [--set k=v ...]
                                    run a pipeline over synthetic frames with a kinematic robot
  run EXPERIMENT [--seeds evaluation|tuning] [--trials N] [--jobs J] [--workers processes|threads] [--out DIR] [--resume] [--quiet] [--shard K/N] [--set k=v ...] [--methods PATTERNS]
                                    run an experiment in the simulator; print its table
                                    (--shard: only part K of N, into DIR/shards/K; then merge;
                                    --methods a,b_*: only the methods these names or patterns match)
  merge DIR [--no-figures]          merge the shards of DIR/shards/ into DIR; print the table
  slurm EXPERIMENT --shards N --out DIR [--partition P] [--time T] [--cpus C] [--mem M] [--account A] [--qos Q]
        [--setup LINE ...] [--sbatch-option OPT ...] [--seeds S] [--trials N] [--set k=v ...] [--methods PATTERNS] [--dry-run] [--wait]
                                    write a Slurm array job of N shards and a dependent merge job; submit them
  replay FILE (--images DIR [--odom CSV] | --bag FILE --image-topic T [--odom-topic O]) [--out DIR] [--video] [--strict]
         [--frame-rate HZ] [--control-rate HZ] [--set k=v ...]
                                    run a pipeline over recorded frames; write overlay images (and a video)
  topomap record EXPERIMENT --out DIR [--trial I] [--seeds evaluation|tuning] [--set k=v ...]
                                    record trial I's topological map on the prior layer (the experiment's topomap: recorder)
  topomap from-bag BAG --image-topic T --out DIR [--dt S] [--odom-topic O]
                                    a topological map from a recorded drive: one image every S seconds (ROS 1 builds)
  dataset generate CONFIG --out DIR [--trajectories N] [--set k=v ...]
                                    write a training dataset (visualnav-transformer layout) from procedural worlds
  --version                         print the version
  --help                            print this help

plugins are searched in $SAFERPATH_PLUGIN_PATH (':'-separated), the file's plugin_paths:, and the
folder installed with saferpath.
exit codes: 0 ok, 1 usage, 2 invalid configuration, 3 plugin error, 4 runtime error.
)";

int run(const std::vector<std::string>& words) {
  using namespace saferpath::cli;
  if (words.empty()) {
    std::cerr << kUsage;
    return kExitUsage;
  }
  const std::string& command = words[0];
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kUsage;
    return kExitOk;
  }
  if (command == "--version") {
    std::cout << "saferpath " SAFERPATH_VERSION_STRING " (plugin ABI " << SAFERPATH_ABI_MAJOR << "."
              << SAFERPATH_ABI_MINOR << ")\n";
    return kExitOk;
  }
  const std::string sub = words.size() > 1 ? words[1] : "";
  const auto rest = [&](std::size_t from) { return std::vector<std::string>(words.begin() + static_cast<long>(std::min(from, words.size())), words.end()); };
  if (command == "plugins" && sub == "list") return plugins_list(parse_arguments(rest(2), {"--config"}, {}));
  if (command == "plugins" && sub == "describe")
    return plugins_describe(parse_arguments(rest(2), {"--interface", "--config"}, {}));
  if (command == "config" && sub == "dump") return config_dump(parse_arguments(rest(2), {"--set"}, {}));
  if (command == "config" && sub == "reference") return config_reference(parse_arguments(rest(2), {}, {}));
  if (command == "validate") return validate(parse_arguments(rest(1), {"--set"}, {}));
  if (command == "run")
    return saferpath::cli::run(
        parse_arguments(rest(1), {"--set", "--methods", "--seeds", "--trials", "--jobs", "--workers", "--out", "--shard"},
                        {"--resume", "--quiet"}));
  if (command == "merge") return merge(parse_arguments(rest(1), {}, {"--no-figures"}));
  if (command == "slurm")
    return slurm(parse_arguments(rest(1),
                                 {"--set", "--methods", "--seeds", "--trials", "--shards", "--out", "--partition", "--time", "--cpus", "--mem",
                                  "--account", "--qos", "--setup", "--sbatch-option"},
                                 {"--dry-run", "--wait"}));
  if (command == "replay")
    return replay(parse_arguments(rest(1),
                                  {"--set", "--images", "--odom", "--bag", "--image-topic", "--odom-topic", "--out",
                                   "--frame-rate", "--control-rate"},
                                  {"--video", "--strict"}));
  if (command == "topomap" && sub == "record")
    return topomap_record(parse_arguments(rest(2), {"--set", "--trial", "--out", "--seeds"}, {}));
  if (command == "topomap" && sub == "from-bag")
    return topomap_from_bag(parse_arguments(rest(2), {"--image-topic", "--odom-topic", "--dt", "--out"}, {}));
  if (command == "dataset" && sub == "generate")
    return dataset_generate(parse_arguments(rest(2), {"--set", "--out", "--trajectories"}, {}));
  if (command == "dry-run")
    return dry_run(parse_arguments(rest(1), {"--set", "--frames", "--frame-rate", "--control-rate"}, {}));
  throw UsageError("unknown command '" + command + (sub.empty() ? "" : " " + sub) + "'");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace saferpath::cli;
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    std::cerr << "saferpath: " << e.what() << "\n(see saferpath --help)\n";
    return kExitUsage;
  } catch (const saferpath::ConfigError& e) {
    std::cerr << e.what() << "\n"
              << e.diagnostics().size() << " configuration error" << (e.diagnostics().size() == 1 ? "" : "s") << "\n";
    return kExitInvalidConfig;
  } catch (const saferpath::PluginError& e) {
    std::cerr << "saferpath: plugin error: " << e.what() << "\n";
    return kExitPluginError;
  } catch (const saferpath::PluginLoadError& e) {
    std::cerr << "saferpath: plugin error: " << e.what() << "\n";
    return kExitPluginError;
  } catch (const std::exception& e) {
    std::cerr << "saferpath: error: " << e.what() << "\n";
    return kExitRuntimeError;
  }
}
